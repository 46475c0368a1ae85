// SPDX-License-Identifier: GPL-2.0-or-later
// decimate keeps closed meshes closed, manifold and outward, and hits its target within 1 %.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "pipeline/mesh/check.h"
#include "pipeline/mesh/decimate.h"
#include "tests/pipeline/mesh/mesh_fixtures.h"

namespace ae::mesh {
namespace {

using ::testing::HasSubstr;

void expect_within_one_percent(std::size_t got, std::size_t want) {
  const double slack = std::max(1.0, 0.01 * static_cast<double>(want));
  EXPECT_LE(std::fabs(static_cast<double>(got) - static_cast<double>(want)), slack) << got << " vs target " << want;
}

TEST(MeshDecimate, IcosphereToTriangleCount) {
  const TriMesh sphere = test::icosphere(4);  // 5120 triangles, r = 10 mm
  const MeshReport before = check(sphere);
  ASSERT_TRUE(before.closed && before.manifold && before.oriented) << describe(before);
  for (const std::size_t target : {2000u, 1000u, 500u, 100u}) {
    SCOPED_TRACE(target);
    auto r = decimate(sphere, DecimateTarget{target, std::nullopt});
    ASSERT_TRUE(r.ok()) << r.error().message();
    const MeshReport after = check(*r);
    expect_within_one_percent(after.triangles, target);
    EXPECT_TRUE(after.closed && after.manifold && after.oriented) << describe(after);
    EXPECT_EQ(after.degenerate_triangles, 0u);
    EXPECT_EQ(after.components, 1u);
    // A coarse polyhedron in a sphere must lose volume: ~12 % at 100 triangles.
    EXPECT_NEAR(after.volume_mm3, before.volume_mm3, (target >= 500 ? 0.05 : 0.2) * before.volume_mm3);
    EXPECT_EQ(r->source, "icosphere");
  }
}

TEST(MeshDecimate, IcosphereToRatio) {
  const TriMesh sphere = test::icosphere(5);  // 20480 triangles
  auto r = decimate(sphere, DecimateTarget{std::nullopt, 0.1});
  ASSERT_TRUE(r.ok()) << r.error().message();
  expect_within_one_percent(r->triangles.size(), 2048);
  const MeshReport after = check(*r);
  EXPECT_TRUE(after.closed && after.manifold && after.oriented) << describe(after);
}

TEST(MeshDecimate, TargetAtOrAboveInputReturnsInput) {
  const TriMesh cube = test::cube_mesh();
  auto r = decimate(cube, DecimateTarget{12u, std::nullopt});
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->triangles, cube.triangles);
  r = decimate(cube, DecimateTarget{std::nullopt, 1.0});
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->triangles.size(), 12u);
}

TEST(MeshDecimate, CubeToTetrahedronIsTheLimit) {
  auto r = decimate(test::cube_mesh(), DecimateTarget{4u, std::nullopt});
  ASSERT_TRUE(r.ok()) << r.error().message();
  EXPECT_EQ(r->triangles.size(), 4u);
  EXPECT_TRUE(check(*r).closed);
}

TEST(MeshDecimate, ImpossibleOrBadTargetsAreErrors) {
  const TriMesh cube = test::cube_mesh();
  auto r = decimate(cube, DecimateTarget{2u, std::nullopt});
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message(),
            "failed to decimate \"cube\": cannot reduce a closed mesh to 2 triangles (a closed mesh needs at least 4)");
  r = decimate(cube, DecimateTarget{});
  ASSERT_FALSE(r.ok());
  EXPECT_THAT(r.error().message(), HasSubstr("no target"));
  r = decimate(cube, DecimateTarget{6u, 0.5});
  ASSERT_FALSE(r.ok());
  EXPECT_THAT(r.error().message(), HasSubstr("not both"));
  r = decimate(cube, DecimateTarget{std::nullopt, 1.5});
  ASSERT_FALSE(r.ok());
  EXPECT_THAT(r.error().message(), HasSubstr("ratio 1.5 is not in (0, 1]"));
  r = decimate(cube, DecimateTarget{0u, std::nullopt});
  ASSERT_FALSE(r.ok());
}

TEST(MeshDecimate, NonManifoldInputIsRejected) {
  TriMesh m = test::icosphere(2);
  m.positions.push_back({0, 0, 50});
  m.triangles.push_back({m.triangles[0][0], m.triangles[0][1], static_cast<std::uint32_t>(m.positions.size() - 1)});
  auto r = decimate(m, DecimateTarget{100u, std::nullopt});
  ASSERT_FALSE(r.ok());
  EXPECT_THAT(r.error().message(), HasSubstr("non-manifold"));
}

TEST(MeshDecimate, ManyMeshesInParallelKeepOrder) {
  std::vector<TriMesh> meshes{test::icosphere(3), test::icosphere(2), test::icosphere(3, 5.0f)};
  meshes[2].source = "small sphere";
  auto r = decimate_all(meshes, DecimateTarget{std::nullopt, 0.25}, 2);
  ASSERT_TRUE(r.ok()) << r.error().message();
  ASSERT_EQ(r->size(), 3u);
  expect_within_one_percent((*r)[0].triangles.size(), 320);
  expect_within_one_percent((*r)[1].triangles.size(), 80);
  EXPECT_EQ((*r)[2].source, "small sphere");
  for (const TriMesh& m : *r) EXPECT_TRUE(check(m).closed);
}

TEST(MeshDecimate, IsDeterministic) {
  const TriMesh sphere = test::icosphere(4);
  auto a = decimate(sphere, DecimateTarget{777u, std::nullopt});
  auto b = decimate(sphere, DecimateTarget{777u, std::nullopt});
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_EQ(a->triangles, b->triangles);
  EXPECT_EQ(a->positions, b->positions);
}

}  // namespace
}  // namespace ae::mesh
