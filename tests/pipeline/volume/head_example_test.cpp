// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/volume/head_example.h"

#include <gtest/gtest.h>

#include "pipeline/volume/make_manifold.h"
#include "tests/pipeline/volume/mesh_topology.h"
#include "tests/support/shared_data.h"

namespace ae::volume {
namespace {

TEST(VolumeMakeManifold, SplitsABowTieVertexAndFlipsAMisfit) {
  mesh::TriMesh m;
  // Two tetrahedra touching at vertex 0 (a non-manifold vertex), the last face wound wrongly.
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {-1, 0, 0}, {0, -1, 0}, {0, 0, -1}};
  m.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}, {0, 4, 5}, {0, 5, 6}, {0, 6, 4}, {4, 5, 6}};
  ManifoldFixReport report;
  const mesh::TriMesh fixed = make_manifold(m, &report);
  EXPECT_EQ(report.split_vertices, 1u);
  EXPECT_EQ(report.dropped, 0u);
  EXPECT_EQ(report.flipped, 1u);
  EXPECT_EQ(fixed.positions.size(), 8u);
  const auto topo = test::topology(fixed);
  EXPECT_TRUE(topo.closed_manifold());
}

TEST(VolumeHeadExample, MissingFileIsNamed) {
  auto ex = load_head_example("/nonexistent/Cranium.inv3");
  ASSERT_FALSE(ex.ok());
  EXPECT_NE(ex.error().message().find("failed to load the head example /nonexistent/Cranium.inv3: failed to read \"/nonexistent/Cranium.inv3\": no such file"),
            std::string::npos)
      << ex.error().message();
}

TEST(VolumeHeadExample, CraniumThreeLayersInThePatientFrame) {
  AE_SKIP_UNLESS_EXISTS(std::filesystem::path(kCraniumInv3));
  HeadExampleOptions options;
  // Decimate the bone and the airways (the slow part is OpenMesh's decimater; the skin is kept
  // whole to keep the test short).
  options.bone_triangles = 200000;
  options.skin_triangles = 0;
  options.airway_triangles = 20000;
  auto ex = load_head_example(kCraniumInv3, options);
  ASSERT_TRUE(ex.ok()) << ex.error().message();
  EXPECT_LE(ex->bone.triangles.size(), 200000u * 101 / 100);
  EXPECT_GT(ex->bone.triangles.size(), 190000u);
  // 280,251 saved, less the head rest (and small loose pieces) that InVesalius included.
  EXPECT_GT(ex->skin.triangles.size(), 150000u);
  EXPECT_LT(ex->skin.triangles.size(), 280251u);
  EXPECT_GE(ex->bone_parts_dropped, 1u);
  EXPECT_GE(ex->skin_parts_dropped, 1u);
  EXPECT_LE(ex->airways.triangles.size(), 20000u * 101 / 100);
  // The bone is open where the scan ends; all are manifold and consistently wound.
  EXPECT_TRUE(ex->bone_check.manifold) << mesh::describe(ex->bone_check);
  EXPECT_TRUE(ex->skin_check.manifold) << mesh::describe(ex->skin_check);
  EXPECT_TRUE(ex->airways_check.closed) << mesh::describe(ex->airways_check);
  EXPECT_TRUE(ex->airways_check.manifold);
  EXPECT_TRUE(ex->airways_check.oriented);
  EXPECT_GT(ex->airways_check.volume_mm3, 30e3);
  EXPECT_LT(ex->airways_check.volume_mm3, 90e3);
  // Patient frame: the nose (skin's +y extreme) is in front, the bone inside the skin's box,
  // the airways inside both.
  const mesh::Box3 skin = mesh::bounds(ex->skin);
  const mesh::Box3 bone = mesh::bounds(ex->bone);
  const mesh::Box3 air = mesh::bounds(ex->airways);
  EXPECT_GT(skin.max[1], bone.max[1] + 5.0f);
  for (std::size_t a = 0; a < 3; ++a) {
    EXPECT_GE(air.min[a], skin.min[a]);
    EXPECT_LE(air.max[a], skin.max[a]);
  }
  EXPECT_NE(ex->attribution.find("Renato Archer"), std::string::npos);
  EXPECT_NE(ex->attribution.find("GPL-2"), std::string::npos);
  EXPECT_NE(ex->attribution.find("invesalius-examples"), std::string::npos);
}

}  // namespace
}  // namespace ae::volume
