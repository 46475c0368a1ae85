// SPDX-License-Identifier: GPL-2.0-or-later
// weld, remove_degenerate and check on hand-made meshes whose answers are known.
#include <gtest/gtest.h>

#include "pipeline/mesh/check.h"
#include "pipeline/mesh/remove_degenerate.h"
#include "pipeline/mesh/weld.h"
#include "tests/pipeline/mesh/mesh_fixtures.h"

namespace ae::mesh {
namespace {

/// The cube with every triangle owning its own three vertices (like STL or VTK normal seams).
TriMesh split_cube(float jitter = 0.0f) {
  const TriMesh c = test::cube_mesh();
  TriMesh s;
  s.source = "split cube";
  for (const Triangle& t : c.triangles) {
    Triangle n{};
    for (int i = 0; i < 3; ++i) {
      Vec3f p = c.positions[t[std::size_t(i)]];
      p[0] += jitter * static_cast<float>(s.positions.size() % 3);  // 0, 1 or 2 × jitter
      s.positions.push_back(p);
      n[std::size_t(i)] = static_cast<std::uint32_t>(s.positions.size() - 1);
    }
    s.triangles.push_back(n);
  }
  return s;
}

TEST(MeshCheck, CubeIsClosedManifoldOriented) {
  const MeshReport r = check(test::cube_mesh());
  EXPECT_EQ(r.vertices, 8u);
  EXPECT_EQ(r.triangles, 12u);
  EXPECT_EQ(r.boundary_edges, 0u);
  EXPECT_EQ(r.nonmanifold_edges, 0u);
  EXPECT_EQ(r.inconsistent_edges, 0u);
  EXPECT_EQ(r.degenerate_triangles, 0u);
  EXPECT_EQ(r.components, 1u);
  EXPECT_TRUE(r.closed && r.manifold && r.oriented);
  EXPECT_NEAR(r.area_mm2, 6.0, 1e-12);
  EXPECT_NEAR(r.volume_mm3, 1.0, 1e-12);
  EXPECT_EQ(describe(r), "8 vertices, 12 triangles, closed, manifold, oriented, 1 component, area 6.0 mm², volume 1.0 mm³");
}

TEST(MeshCheck, InsideOutCubeIsNotOriented) {
  TriMesh m = test::cube_mesh();
  for (Triangle& t : m.triangles) std::swap(t[1], t[2]);
  const MeshReport r = check(m);
  EXPECT_TRUE(r.closed);
  EXPECT_EQ(r.inconsistent_edges, 0u);
  EXPECT_FALSE(r.oriented);
  EXPECT_NEAR(r.volume_mm3, -1.0, 1e-12);
}

TEST(MeshCheck, OneFlippedTriangleGivesThreeInconsistentEdges) {
  TriMesh m = test::cube_mesh();
  std::swap(m.triangles[4][1], m.triangles[4][2]);
  const MeshReport r = check(m);
  EXPECT_EQ(r.inconsistent_edges, 3u);
  EXPECT_FALSE(r.oriented);
}

TEST(MeshCheck, OpenBoxHasBoundary) {
  TriMesh m = test::cube_mesh();
  m.triangles.erase(m.triangles.begin() + 2, m.triangles.begin() + 4);  // remove the top
  const MeshReport r = check(m);
  EXPECT_EQ(r.boundary_edges, 4u);
  EXPECT_FALSE(r.closed);
  EXPECT_TRUE(r.oriented) << "open meshes are oriented when the winding agrees";
}

TEST(MeshCheck, FinIsNonManifoldAndComponentsCount) {
  TriMesh m = test::cube_mesh();
  m.positions.push_back({0.5f, -1.0f, 0.0f});
  m.triangles.push_back({0, 1, 8});  // third triangle on edge 0-1
  TriMesh t = test::tetrahedron();
  for (Triangle tri : t.triangles) {
    for (auto& v : tri) v += static_cast<std::uint32_t>(m.positions.size());
    m.triangles.push_back(tri);
  }
  for (Vec3f p : t.positions) {
    p[0] += 5.0f;
    m.positions.push_back(p);
  }
  const MeshReport r = check(m);
  EXPECT_EQ(r.nonmanifold_edges, 1u);
  EXPECT_FALSE(r.manifold);
  EXPECT_EQ(r.components, 2u);
}

TEST(MeshWeld, SplitCubeWeldsToEightVerticesAndCloses) {
  const TriMesh s = split_cube();
  EXPECT_EQ(s.positions.size(), 36u);
  EXPECT_FALSE(check(s).closed);
  const TriMesh w = weld(s);
  EXPECT_EQ(w.positions.size(), 8u);
  EXPECT_EQ(w.triangles.size(), 12u);
  EXPECT_EQ(w.source, "split cube");
  const MeshReport r = check(w);
  EXPECT_TRUE(r.closed && r.manifold && r.oriented) << describe(r);
}

TEST(MeshWeld, ToleranceDecidesWhatMerges) {
  const TriMesh s = split_cube(1e-4f);  // copies up to 2e-4 mm apart
  EXPECT_GT(weld(s, 1e-5f).positions.size(), 8u);
  EXPECT_EQ(weld(s, 1e-3f).positions.size(), 8u);
  EXPECT_EQ(weld(split_cube(), 0.0f).positions.size(), 8u) << "tolerance 0 merges identical positions";
}

TEST(MeshWeld, NeighbourCellsAreSearched) {
  // Two points 0.4 tolerance apart straddling a cell border must merge.
  TriMesh m;
  m.positions = {{0.99999f, 0, 0}, {1.00001f, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  m.triangles = {{0, 2, 3}, {1, 3, 2}};
  const TriMesh w = weld(m, 1e-4f);
  EXPECT_EQ(w.positions.size(), 3u);
  EXPECT_EQ(w.triangles[0][0], w.triangles[1][0]);
}

TEST(MeshWeld, UnusedVerticesAreDropped) {
  TriMesh m = test::tetrahedron();
  m.positions.push_back({9, 9, 9});
  EXPECT_EQ(weld(m).positions.size(), 4u);
}

TEST(MeshDegenerate, RepeatedIndexAndZeroAreaAreRemoved) {
  TriMesh m = test::cube_mesh();
  m.positions.push_back({0.5f, 0.0f, 0.0f});  // on edge 0-1
  m.triangles.push_back({0, 0, 1});           // repeated index
  m.triangles.push_back({0, 8, 1});           // collinear
  EXPECT_EQ(check(m).degenerate_triangles, 2u);
  std::size_t removed = 0;
  const TriMesh c = remove_degenerate(m, &removed);
  EXPECT_EQ(removed, 2u);
  EXPECT_EQ(c.triangles.size(), 12u);
  EXPECT_EQ(c.positions.size(), 8u) << "the vertex only the degenerate triangle used is gone";
  EXPECT_TRUE(check(c).closed);
}

TEST(MeshDegenerate, ThinButValidTriangleIsKept) {
  TriMesh m;
  m.positions = {{0, 0, 0}, {100, 0, 0}, {50, 1e-3f, 0}};
  m.triangles = {{0, 1, 2}};
  EXPECT_FALSE(is_degenerate(m, m.triangles[0]));
  std::size_t removed = 9;
  EXPECT_EQ(remove_degenerate(m, &removed).triangles.size(), 1u);
  EXPECT_EQ(removed, 0u);
}

TEST(MeshCheck, PieceLabelsJoinTrianglesThroughSharedVertices) {
  TriMesh m;
  // Two triangles sharing vertex 2, a separate triangle, and an unused vertex 7.
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {5, 0, 0}, {6, 0, 0}, {5, 1, 0}, {9, 9, 9}};
  m.triangles = {{0, 1, 2}, {2, 3, 1}, {4, 5, 6}};
  const std::vector<std::uint32_t> label = piece_labels(m);
  ASSERT_EQ(label.size(), 8u);
  EXPECT_EQ(label[0], label[1]);
  EXPECT_EQ(label[0], label[3]);
  EXPECT_EQ(label[4], label[6]);
  EXPECT_NE(label[0], label[4]);
  EXPECT_EQ(label[7], 7u);
  EXPECT_EQ(label[label[0]], label[0]) << "a label is a vertex of its piece";
  EXPECT_EQ(check(m).components, 2u);
  EXPECT_TRUE(piece_labels(TriMesh{}).empty());
}

}  // namespace
}  // namespace ae::mesh
