// SPDX-License-Identifier: GPL-2.0-or-later
// Bad input to the unfolder: every mesh defect and every bad option gets an error that names it.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "pipeline/papercraft/unfold.h"
#include "tests/pipeline/papercraft/papercraft_meshes.h"

namespace ae::papercraft {
namespace {

std::string error_of(const mesh::TriMesh& m, const UnfoldOptions& o = {}) {
  auto net = unfold(m, o);
  if (net.ok()) return "unfolded";
  EXPECT_EQ(net.error().kind(), ErrorKind::invalid_input) << net.error().message();
  return net.error().message();
}

TEST(UnfoldErrors, OpenMesh) {
  mesh::TriMesh m = test::cube();
  m.triangles.pop_back();
  EXPECT_FALSE(check_unfoldable(m).ok());
  const std::string e = error_of(m);
  EXPECT_NE(e.find("not closed: 3 open edges (one face only), e.g. between vertices"), std::string::npos) << e;
}

TEST(UnfoldErrors, NonManifoldEdge) {
  // Two tetrahedra sharing the edge 0-1: four faces on it.
  mesh::TriMesh m = test::tetrahedron();
  m.positions.push_back({20, -30, -30});
  m.positions.push_back({20, -40, 10});
  m.triangles.push_back({0, 1, 4});
  m.triangles.push_back({1, 5, 4});
  m.triangles.push_back({0, 4, 5});
  m.triangles.push_back({0, 5, 1});
  const std::string e = error_of(m);
  EXPECT_NE(e.find("1 non-manifold edge (three or more faces), e.g. between vertices 0 and 1"), std::string::npos) << e;
}

TEST(UnfoldErrors, NonManifoldVertex) {
  mesh::TriMesh m = test::tetrahedron();
  // A second tetrahedron touching the first only at vertex 3, pointing up.
  m.positions.push_back({0, 0, 80});
  m.positions.push_back({40, 0, 80});
  m.positions.push_back({0, 40, 80});
  // apex 3 at (0,0,40), base at z = 80: faces outward
  m.triangles.push_back({4, 5, 6});
  m.triangles.push_back({3, 5, 4});
  m.triangles.push_back({3, 4, 6});
  m.triangles.push_back({3, 6, 5});
  const std::string e = error_of(m);
  EXPECT_NE(e.find("1 non-manifold vertex (faces touching only at the vertex), e.g. vertex 3"), std::string::npos) << e;
}

TEST(UnfoldErrors, GenusOne) {
  const std::string e = error_of(test::torus());
  EXPECT_NE(e.find("genus 1 (Euler characteristic 0)"), std::string::npos) << e;
}

TEST(UnfoldErrors, InconsistentOrientation) {
  mesh::TriMesh m = test::cube();
  std::swap(m.triangles[0][1], m.triangles[0][2]);
  const std::string e = error_of(m);
  EXPECT_NE(e.find("not consistently oriented: 3 edges run the same way in both faces"), std::string::npos) << e;
}

TEST(UnfoldErrors, InsideOut) {
  mesh::TriMesh m = test::tetrahedron();
  for (auto& t : m.triangles) std::swap(t[1], t[2]);
  const std::string e = error_of(m);
  EXPECT_NE(e.find("oriented inwards"), std::string::npos) << e;
}

TEST(UnfoldErrors, DegenerateFace) {
  mesh::TriMesh m = test::tetrahedron();
  m.positions[3] = {20, 20, 0};  // the midpoint of 1-2: face 1-2-3 has no area
  const std::string e = error_of(m);
  EXPECT_NE(e.find("degenerate face (zero area or a zero-length edge), e.g. face"), std::string::npos) << e;
  m = test::tetrahedron();
  m.triangles[3] = {1, 2, 2};
  EXPECT_NE(error_of(m).find("degenerate"), std::string::npos);
}

TEST(UnfoldErrors, EmptyNaNAndOutOfRange) {
  EXPECT_NE(error_of(mesh::TriMesh{}).find("no faces"), std::string::npos);
  mesh::TriMesh m = test::tetrahedron();
  m.positions[2][1] = std::numeric_limits<float>::quiet_NaN();
  EXPECT_NE(error_of(m).find("vertex 2 is not finite"), std::string::npos);
  m = test::tetrahedron();
  m.triangles[1][2] = 99;
  EXPECT_NE(error_of(m).find("face 1 uses vertex 99, the mesh has 4 vertices"), std::string::npos);
}

TEST(UnfoldErrors, FaceLargerThanThePage) {
  const std::string e = error_of(test::tetrahedron(400));
  EXPECT_NE(e.find("face 0 is 565.7 mm across, the printable area of A4 with 10 mm margins is 190 x 277 mm"),
            std::string::npos)
      << e;
  EXPECT_TRUE(check_unfoldable(test::tetrahedron(400)).ok());  // topology alone is fine
}

TEST(UnfoldErrors, BadTabHeights) {
  UnfoldOptions o;
  for (double tab : {std::nan(""), -1.0, 0.0, std::numeric_limits<double>::infinity()}) {
    o.tab_mm = tab;
    EXPECT_NE(error_of(test::cube(), o).find("must be a positive number"), std::string::npos) << tab;
  }
  o.tab_mm = 1e-9;
  EXPECT_NE(error_of(test::cube(), o).find("tab height 1e-09 mm is below 0.1 mm, too small to glue"),
            std::string::npos);
  o.tab_mm = 1000;
  EXPECT_NE(error_of(test::cube(), o).find("tab height 1000 mm is too large for the printable area 190 x 277 mm"),
            std::string::npos);
}

TEST(UnfoldErrors, BadSheetAndAngles) {
  UnfoldOptions o;
  o.sheet = {210, 297, 120, "A4"};
  EXPECT_NE(error_of(test::cube(), o).find("leave no printable area"), std::string::npos);
  o.sheet = {std::nan(""), 297, 10, "A4"};
  EXPECT_NE(error_of(test::cube(), o).find("is not a sheet"), std::string::npos);
  o = {};
  o.flat_fold_deg = std::nan("");
  EXPECT_NE(error_of(test::cube(), o).find("flat fold angle"), std::string::npos);
  o = {};
  o.single_piece = true;
  o.time_budget_s = -1;
  EXPECT_NE(error_of(test::cube(), o).find("time budget -1 s"), std::string::npos);
}

TEST(UnfoldErrors, AFaceTooBigForItsTabsIsNamed) {
  // A regular tetrahedron of 189.5 mm edges: each face fits 190 mm, but not with a 40 mm tab.
  mesh::TriMesh m;
  m.positions = {{67, 67, 67}, {67, -67, -67}, {-67, 67, -67}, {-67, -67, 67}};
  m.triangles = {{0, 1, 2}, {0, 2, 3}, {0, 3, 1}, {1, 3, 2}};
  UnfoldOptions o;
  o.sheet = {200, 200, 5, "square"};
  o.tab_mm = 40;
  EXPECT_EQ(error_of(m), "unfolded");  // 5 mm tabs fit
  const std::string e = error_of(m, o);
  EXPECT_NE(e.find("with its tabs does not fit the printable area of square (190 x 190 mm)"), std::string::npos) << e;
}

}  // namespace
}  // namespace ae::papercraft
