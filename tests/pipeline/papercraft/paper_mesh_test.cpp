// SPDX-License-Identifier: GPL-2.0-or-later
// The paper mesh (issue 9 §1): counts, closure, genus, orientation, angle guard, enclosure,
// wrapped meshes, determinism and bad input, on a sphere and on non-convex scenes.
#include "pipeline/papercraft/paper_mesh.h"

#include <gtest/gtest.h>

#include <climits>
#include <cmath>
#include <limits>

#include "pipeline/papercraft/closest_point.h"
#include "pipeline/papercraft/enclosure.h"
#include "pipeline/papercraft/shrink_wrap.h"
#include "tests/pipeline/papercraft/paper_mesh_checks.h"
#include "tests/support/icosphere.h"

namespace ae::papercraft {
namespace {

using test::count_outside;
using test::expect_closed_genus0;
using test::smallest_angle_deg;

PaperMeshOptions with_target(int n) {
  PaperMeshOptions o;
  o.target_triangles = n;
  return o;
}

double distance(const mesh::Vec3f& p, const std::array<double, 3>& c) {
  return std::sqrt((p[0] - c[0]) * (p[0] - c[0]) + (p[1] - c[1]) * (p[1] - c[1]) + (p[2] - c[2]) * (p[2] - c[2]));
}

/// Two spheres 30 mm apart (radius 10): the paper must bridge a concave gap.
struct TwoSpheres {
  mesh::TriMesh left = ae::test::icosphere(3, 10.0, {-20, 0, 0});
  mesh::TriMesh right = ae::test::icosphere(3, 10.0, {20, 0, 0});
  std::vector<std::vector<const mesh::TriMesh*>> layers{{&left}, {&right}};
};

/// An L of two boxes joined at a corner (one layer, two meshes): a concave corner.
mesh::TriMesh box(std::array<float, 3> lo, std::array<float, 3> hi) {
  mesh::TriMesh m;
  for (int i = 0; i < 8; ++i)
    m.positions.push_back({(i & 1) ? hi[0] : lo[0], (i & 2) ? hi[1] : lo[1], (i & 4) ? hi[2] : lo[2]});
  m.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                 {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  m.source = "box";
  return m;
}

TEST(PaperMesh, SphereAt48IsClosedGenus0EnclosesAndSitsAtTheOffset) {
  const mesh::TriMesh sphere = ae::test::icosphere(3, 20.0, {5, -3, 7});
  auto r = make_paper_meshes({{&sphere}}, PaperMeshOptions{});
  ASSERT_TRUE(r.ok()) << r.error().message();
  const mesh::TriMesh& paper = r->paper;
  EXPECT_EQ(paper.triangles.size(), 48u);
  EXPECT_EQ(paper.positions.size(), 26u);
  expect_closed_genus0(paper);
  EXPECT_GE(smallest_angle_deg(paper), 15.0 - 1e-3);
  EXPECT_NEAR(r->min_angle_deg, smallest_angle_deg(paper), 1e-3);
  EXPECT_EQ(count_outside(paper, {&sphere}), 0u);
  // Every paper vertex ends near radius + offset (enclosure pushes may add a little, never remove).
  for (const auto& p : paper.positions) {
    EXPECT_GT(distance(p, {5, -3, 7}), 20.0 + 4.5);
    EXPECT_LT(distance(p, {5, -3, 7}), 20.0 + 5.0 + 6.0);
  }
  ASSERT_EQ(r->wrapped.size(), 1u);
  EXPECT_EQ(r->wrapped[0].triangles, paper.triangles);
}

class PaperMeshCounts : public ::testing::TestWithParam<int> {};

TEST_P(PaperMeshCounts, ExactCountClosedGenus0GuardedEnclosing) {
  const mesh::TriMesh sphere = ae::test::icosphere(3, 30.0);
  auto r = make_paper_meshes({{&sphere}}, with_target(GetParam()));
  ASSERT_TRUE(r.ok()) << r.error().message();
  EXPECT_EQ(static_cast<int>(r->paper.triangles.size()), paper_triangle_count(GetParam()));
  expect_closed_genus0(r->paper);
  EXPECT_GE(smallest_angle_deg(r->paper), 15.0 - 1e-3);
  EXPECT_EQ(count_outside(r->paper, {&sphere}), 0u);
  EXPECT_EQ(test::self_intersections(r->paper), 0u);
  ASSERT_EQ(r->wrapped.size(), 1u);
  expect_closed_genus0(r->wrapped[0]);
}

INSTANTIATE_TEST_SUITE_P(PowersAndOthers, PaperMeshCounts, ::testing::Values(12, 48, 192, 768, 100, 14, 1200));

TEST(PaperMesh, OddTargetRoundsUpToEven) {
  EXPECT_EQ(paper_triangle_count(101), 102);
  EXPECT_EQ(paper_triangle_count(100), 100);
  const mesh::TriMesh sphere = ae::test::icosphere(2, 30.0);
  auto r = make_paper_meshes({{&sphere}}, with_target(101));
  ASSERT_TRUE(r.ok()) << r.error().message();
  EXPECT_EQ(r->paper.triangles.size(), 102u);
  expect_closed_genus0(r->paper);
}

TEST(PaperMesh, TwoSeparatedSpheresAreBothEnclosedAndEachWrappedAlone) {
  TwoSpheres scene;
  auto r = make_paper_meshes(scene.layers, with_target(192));
  ASSERT_TRUE(r.ok()) << r.error().message();
  expect_closed_genus0(r->paper);
  EXPECT_GE(smallest_angle_deg(r->paper), 15.0 - 1e-3);
  EXPECT_EQ(count_outside(r->paper, {&scene.left, &scene.right}), 0u);
  EXPECT_LE(test::largest_fold_deg(r->paper), 150.0 + 1e-3);  // the fold guard: no face folded back
  EXPECT_EQ(test::self_intersections(r->paper), 0u);
  ASSERT_EQ(r->wrapped.size(), 2u);
  for (std::size_t l = 0; l < 2; ++l) {
    SCOPED_TRACE(l);
    const mesh::TriMesh& w = r->wrapped[l];
    EXPECT_EQ(w.positions.size(), r->paper.positions.size());
    EXPECT_EQ(w.triangles, r->paper.triangles);
    expect_closed_genus0(w);
    EXPECT_GE(smallest_angle_deg(w), 15.0 - 1e-3);
    EXPECT_EQ(count_outside(w, {scene.layers[l][0]}), 0u);
  }
  // Wrapped onto the left sphere alone, the mesh is nearer to it than the paper is on average.
  double paper_sum = 0, wrapped_sum = 0;
  for (std::size_t v = 0; v < r->paper.positions.size(); ++v) {
    paper_sum += distance(r->paper.positions[v], {-20, 0, 0});
    wrapped_sum += distance(r->wrapped[0].positions[v], {-20, 0, 0});
  }
  EXPECT_LT(wrapped_sum, 0.8 * paper_sum);
  // The wrap is tight: the paper stays within the two spheres' box grown by a few offsets.
  for (const auto& p : r->paper.positions) {
    EXPECT_LT(std::fabs(p[0]), 30.0 + 15.0);
    EXPECT_LT(std::fabs(p[1]), 10.0 + 15.0);
  }
}

TEST(PaperMesh, LShapeWithConcaveCornerIsEnclosed) {
  const mesh::TriMesh a = box({0, 0, 0}, {60, 15, 15});
  const mesh::TriMesh b = box({0, 15, 0}, {15, 60, 15});
  for (const int n : {48, 768}) {
    SCOPED_TRACE(n);
    auto r = make_paper_meshes({{&a, &b}}, with_target(n));
    ASSERT_TRUE(r.ok()) << r.error().message();
    expect_closed_genus0(r->paper);
    EXPECT_GE(smallest_angle_deg(r->paper), 15.0 - 1e-3);
    EXPECT_EQ(count_outside(r->paper, {&a, &b}), 0u);
    EXPECT_LE(test::largest_fold_deg(r->paper), 150.0 + 1e-3);
    EXPECT_EQ(test::self_intersections(r->paper), 0u);
  }
}

TEST(PaperMesh, FarFromTheOriginAndTinyScenesWork) {
  const mesh::TriMesh far = ae::test::icosphere(2, 20.0, {1e5, -2e4, 3e3});
  auto r = make_paper_meshes({{&far}}, with_target(192));
  ASSERT_TRUE(r.ok()) << r.error().message();
  expect_closed_genus0(r->paper);
  EXPECT_EQ(count_outside(r->paper, {&far}), 0u);
  const mesh::TriMesh tiny = ae::test::icosphere(2, 0.05);  // 0.1 mm across, offset 5 mm
  auto t = make_paper_meshes({{&tiny}}, with_target(48));
  ASSERT_TRUE(t.ok()) << t.error().message();
  expect_closed_genus0(t->paper);
  EXPECT_EQ(count_outside(t->paper, {&tiny}), 0u);
  EXPECT_GE(smallest_angle_deg(t->paper), 15.0 - 1e-3);
}

TEST(PaperMesh, DeterministicForTheSameInput) {
  TwoSpheres scene;
  auto r1 = make_paper_meshes(scene.layers, with_target(100));
  auto r2 = make_paper_meshes(scene.layers, with_target(100));
  ASSERT_TRUE(r1.ok() && r2.ok());
  EXPECT_EQ(r1->paper.positions, r2->paper.positions);
  EXPECT_EQ(r1->paper.triangles, r2->paper.triangles);
  ASSERT_EQ(r1->wrapped.size(), r2->wrapped.size());
  for (std::size_t l = 0; l < r1->wrapped.size(); ++l) EXPECT_EQ(r1->wrapped[l].positions, r2->wrapped[l].positions);
}

TEST(PaperMesh, ZeroOffsetStillEncloses) {
  const mesh::TriMesh sphere = ae::test::icosphere(3, 20.0);
  PaperMeshOptions o;
  o.offset_mm = 0;
  auto r = make_paper_meshes({{&sphere}}, o);
  ASSERT_TRUE(r.ok()) << r.error().message();
  EXPECT_EQ(count_outside(r->paper, {&sphere}), 0u);
}

void expect_invalid(const Result<PaperMeshes>& r, const std::string& words) {
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().kind(), ErrorKind::invalid_input) << r.error().message();
  EXPECT_NE(r.error().message().find(words), std::string::npos) << r.error().message();
}

TEST(PaperMesh, BadScenesAreClearErrors) {
  expect_invalid(make_paper_meshes({}, {}), "no layer");
  expect_invalid(make_paper_meshes({{}}, {}), "layer 1 has no mesh");
  expect_invalid(make_paper_meshes({{nullptr}}, {}), "layer 1: mesh 0 is missing");
  const mesh::TriMesh empty;
  expect_invalid(make_paper_meshes({{&empty}}, {}), "layer 1 has no triangle");
  mesh::TriMesh nan = ae::test::icosphere(1);
  nan.positions[3][1] = std::numeric_limits<float>::quiet_NaN();
  const mesh::TriMesh sphere = ae::test::icosphere(1);
  expect_invalid(make_paper_meshes({{&sphere}, {&nan}}, {}), "layer 2: \"icosphere\" vertex 3 has a coordinate");
  mesh::TriMesh inf = ae::test::icosphere(1);
  inf.positions[0][2] = std::numeric_limits<float>::infinity();
  expect_invalid(make_paper_meshes({{&inf}}, {}), "not a finite number");
  mesh::TriMesh bad_index = ae::test::icosphere(1);
  bad_index.triangles[5][2] = 9999;
  expect_invalid(make_paper_meshes({{&bad_index}}, {}), "triangle 5 has a vertex index out of range");
  mesh::TriMesh flat;  // only zero-area triangles
  flat.positions = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  flat.triangles = {{0, 1, 2}};
  expect_invalid(make_paper_meshes({{&flat}}, {}), "has no triangle with an area");
}

TEST(PaperMesh, BadOptionsAreClearErrors) {
  const mesh::TriMesh sphere = ae::test::icosphere(1);
  for (const int n : {0, -1, 11, 20001, INT_MAX, INT_MIN}) {
    SCOPED_TRACE(n);
    expect_invalid(make_paper_meshes({{&sphere}}, with_target(n)), "out of range (12 to 20000)");
  }
  for (const double off : {std::nan(""), -1.0, -1e-9, 501.0, std::numeric_limits<double>::infinity()}) {
    SCOPED_TRACE(off);
    PaperMeshOptions o;
    o.offset_mm = off;
    expect_invalid(make_paper_meshes({{&sphere}}, o), "offset of");
  }
  for (const double a : {std::nan(""), -1.0, 31.0}) {
    PaperMeshOptions o;
    o.min_angle_deg = a;
    expect_invalid(make_paper_meshes({{&sphere}}, o), "minimum angle of");
  }
}

TEST(PaperMesh, FlatSceneStillGivesAClosedEnclosingPaper) {
  // A single triangle (zero thickness): the box is grown, so the start is never degenerate.
  mesh::TriMesh tri;
  tri.positions = {{0, 0, 0}, {40, 0, 0}, {0, 30, 0}};
  tri.triangles = {{0, 1, 2}};
  auto r = make_paper_meshes({{&tri}}, with_target(48));
  ASSERT_TRUE(r.ok()) << r.error().message();
  expect_closed_genus0(r->paper);
  EXPECT_EQ(count_outside(r->paper, {&tri}), 0u);
}

// --- the parts on their own ---

TEST(SurfaceIndex, ClosestPointIsOnTheTriangleNotTheNearestVertex) {
  mesh::TriMesh tri;
  tri.positions = {{0, 0, 0}, {10, 0, 0}, {0, 10, 0}};
  tri.triangles = {{0, 1, 2}};
  auto index = SurfaceIndex::build({&tri}, "t");
  ASSERT_TRUE(index.ok()) << index.error().message();
  EXPECT_EQ(index->size(), 1u);
  const ClosestHit h = index->closest({2, 3, 5});
  EXPECT_NEAR(h.point[0], 2, 1e-12);
  EXPECT_NEAR(h.point[1], 3, 1e-12);
  EXPECT_NEAR(h.point[2], 0, 1e-12);
  EXPECT_NEAR(h.squared_distance, 25, 1e-9);
  const ClosestHit e = index->closest({7, 7, 0});  // beyond the hypotenuse: its midpoint
  EXPECT_NEAR(e.point[0], 5, 1e-9);
  EXPECT_NEAR(e.point[1], 5, 1e-9);
  // With a hint: the same answer, or the hint itself when nothing is nearer.
  const ClosestHit with_hint = index->closest({2, 3, 5}, {10, 0, 0});
  EXPECT_NEAR(with_hint.point[0], 2, 1e-12);
  EXPECT_NEAR(with_hint.squared_distance, 25, 1e-9);
  const ClosestHit kept = index->closest({2, 3, 5}, {2, 3, 4});
  EXPECT_EQ(kept.point, (Vec3d{2, 3, 4}));
  EXPECT_NEAR(kept.squared_distance, 1, 1e-12);
}

TEST(InsideTest, RaysThroughEdgesAndVerticesCountOnce) {
  const mesh::TriMesh cube = box({0, 0, 0}, {10, 10, 10});
  const InsideTest t{cube};
  // Vertical rays through the diagonal edge x + y = 10 of the top and bottom faces.
  for (const mesh::Vec3f p : {mesh::Vec3f{5, 5, 5}, mesh::Vec3f{2, 8, 1}, mesh::Vec3f{7, 3, 9.5f}})
    EXPECT_EQ(t.winding_number(p), 1) << p[0] << " " << p[1] << " " << p[2];
  for (const mesh::Vec3f p : {mesh::Vec3f{5, 5, 11}, mesh::Vec3f{5, 5, -1}, mesh::Vec3f{11, 5, 5},
                              mesh::Vec3f{5, 5, 10.001f}, mesh::Vec3f{-0.001f, 5, 5}, mesh::Vec3f{2, 8, -3}})
    EXPECT_EQ(t.winding_number(p), 0) << p[0] << " " << p[1] << " " << p[2];
  // An octahedron: rays through its top vertex (shared by four faces) and through its edges.
  mesh::TriMesh octa;
  octa.positions = {{10, 0, 0}, {-10, 0, 0}, {0, 10, 0}, {0, -10, 0}, {0, 0, 10}, {0, 0, -10}};
  octa.triangles = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  const InsideTest o{octa};
  for (const mesh::Vec3f p :
       {mesh::Vec3f{0, 0, 3}, mesh::Vec3f{0, 0, -9}, mesh::Vec3f{3, 0, 1}, mesh::Vec3f{0, -4, -2}})
    EXPECT_EQ(o.winding_number(p), 1) << p[0] << " " << p[1] << " " << p[2];
  for (const mesh::Vec3f p :
       {mesh::Vec3f{0, 0, 11}, mesh::Vec3f{0, 0, -11}, mesh::Vec3f{6, 0, 6}, mesh::Vec3f{0, 6, -6}})
    EXPECT_EQ(o.winding_number(p), 0) << p[0] << " " << p[1] << " " << p[2];
  EXPECT_EQ(t.winding_number({5, 5, 5}), 1);
  EXPECT_EQ(t.winding_number({5, 5, 9.999f}), 1);
  // Agrees with the solid-angle winding number on a sphere, over a grid crossing its vertices.
  const mesh::TriMesh sphere = ae::test::icosphere(2, 10.0);
  const InsideTest s{sphere};
  int inside = 0;
  for (float x = -12; x <= 12; x += 1.5f)
    for (float y = -12; y <= 12; y += 1.5f)
      for (float z = -12; z <= 12; z += 1.5f) {
        const int w = s.winding_number({x, y, z});
        EXPECT_EQ(w, test::winding(sphere, {x, y, z}) > 0.5 ? 1 : 0) << x << " " << y << " " << z;
        inside += w;
      }
  EXPECT_GT(inside, 500);
}

TEST(ShrinkWrap, GuardRejectsAFlipAndBacksOff) {
  // A square of four triangles around a centre vertex (plus a closing apex is not needed for the guard).
  std::vector<Vec3d> p = {{0, 0, 0}, {10, 0, 0}, {10, 10, 0}, {0, 10, 0}, {5, 5, 0}};
  std::vector<mesh::Triangle> t = {{0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4}};
  GuardedMesh g{p, t, 15, 150};
  EXPECT_EQ(g.try_move(4, {90, 5, 0}), 0.0);  // far outside the square: even 1/8 of it flips a face
  EXPECT_EQ(g.positions()[4], (Vec3d{5, 5, 0}));
  EXPECT_EQ(g.try_move(4, {6, 5, 0}), 1.0);   // a small move is fine
  EXPECT_LT(g.try_move(4, {14, 5, 0}), 1.0);  // past the edge: backs off to a shorter step
  EXPECT_GE(min_angle_deg(g.positions(), g.triangles()), 15.0 - 1e-9);
  EXPECT_LT(g.positions()[4][0], 10.0);
}

TEST(ShrinkWrap, SelfIntersectionGuardKeepsAFaceFromPassingThroughAnother) {
  // Two separate triangles, B above A; lifting A's first corner through B's plane makes A pierce B.
  const std::vector<Vec3d> p = {{0, 0, 0}, {10, 0, 0}, {0, 10, 0}, {-5, -5, 5}, {15, -5, 5}, {-5, 15, 5}};
  const std::vector<mesh::Triangle> t = {{0, 1, 2}, {3, 4, 5}};
  auto as_mesh = [&](const GuardedMesh& g) {
    mesh::TriMesh m;
    for (const Vec3d& x : g.positions()) m.positions.push_back(to_vec3f(x));
    m.triangles = g.triangles();
    return m;
  };
  GuardedMesh free_mesh{p, t, 0, 180};
  EXPECT_EQ(free_mesh.try_move(0, {0, 0, 10}), 1.0);
  EXPECT_EQ(test::self_intersections(as_mesh(free_mesh)), 1u);  // the check can fail
  GuardedMesh guarded{p, t, 0, 180};
  guarded.avoid_self_intersection(2.0);
  EXPECT_LT(guarded.try_move(0, {0, 0, 10}), 1.0);
  EXPECT_EQ(test::self_intersections(as_mesh(guarded)), 0u);
  EXPECT_EQ(guarded.try_move(0, {0, 0, 2}), 1.0);  // staying below B is fine
  EXPECT_EQ(guarded.positions()[0], (Vec3d{0, 0, 2}));
}

}  // namespace
}  // namespace ae::papercraft
