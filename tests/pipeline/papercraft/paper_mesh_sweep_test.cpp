// SPDX-License-Identifier: GPL-2.0-or-later
// Every even count from 12 to 64 and a few large ones on the non-convex two-sphere scene: exact
// count, closed, genus 0, guarded, enclosing, not passing through itself. Slow (label `slow`): many full runs.
#include <gtest/gtest.h>

#include "pipeline/papercraft/paper_mesh.h"
#include "tests/pipeline/papercraft/paper_mesh_checks.h"
#include "tests/support/icosphere.h"

namespace ae::papercraft {
namespace {

TEST(PaperMeshSweep, ManyCountsOnTwoSpheres) {
  const mesh::TriMesh left = ae::test::icosphere(3, 10.0, {-20, 0, 0});
  const mesh::TriMesh right = ae::test::icosphere(3, 14.0, {22, 5, 0});
  std::vector<int> counts;
  for (int n = 12; n <= 64; n += 2) counts.push_back(n);
  for (const int n : {250, 500, 3072, 5000, 20000}) counts.push_back(n);
  for (const int n : counts) {
    SCOPED_TRACE(n);
    PaperMeshOptions o;
    o.target_triangles = n;
    auto r = make_paper_meshes({{&left}, {&right}}, o);
    ASSERT_TRUE(r.ok()) << r.error().message();
    EXPECT_EQ(static_cast<int>(r->paper.triangles.size()), n);
    test::expect_closed_genus0(r->paper);
    EXPECT_GE(test::smallest_angle_deg(r->paper), 15.0 - 1e-3);
    EXPECT_EQ(test::count_outside(r->paper, {&left, &right}), 0u);
    if (n <= 500) {  // brute force: small counts only
      EXPECT_EQ(test::self_intersections(r->paper), 0u);
    }
  }
}

TEST(PaperMeshSweep, LShapeAt768HasNoSelfIntersection) {
  // Two boxes joined at a corner: before the self-intersection guard, the paper's sheets met and
  // crossed in the concave corner at this count.
  auto box = [](std::array<float, 3> lo, std::array<float, 3> hi) {
    mesh::TriMesh m;
    for (int i = 0; i < 8; ++i)
      m.positions.push_back({(i & 1) ? hi[0] : lo[0], (i & 2) ? hi[1] : lo[1], (i & 4) ? hi[2] : lo[2]});
    m.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                   {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
    return m;
  };
  const mesh::TriMesh a = box({0, 0, 0}, {60, 15, 15});
  const mesh::TriMesh b = box({0, 15, 0}, {15, 60, 15});
  PaperMeshOptions o;
  o.target_triangles = 768;
  auto r = make_paper_meshes({{&a, &b}}, o);
  ASSERT_TRUE(r.ok()) << r.error().message();
  test::expect_closed_genus0(r->paper);
  EXPECT_GE(test::smallest_angle_deg(r->paper), 15.0 - 1e-3);
  EXPECT_EQ(test::count_outside(r->paper, {&a, &b}), 0u);
  EXPECT_EQ(test::self_intersections(r->paper), 0u);
}

}  // namespace
}  // namespace ae::papercraft
