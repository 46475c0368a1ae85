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

}  // namespace
}  // namespace ae::papercraft
