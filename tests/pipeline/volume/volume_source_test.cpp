// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/volume/volume_source.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "pipeline/mesh/check.h"
#include "pipeline/volume/make_manifold.h"
#include "tests/pipeline/volume/cranium.h"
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

// A 40 x 40 x 30 CT (1 mm, 2 mm slices) of -1000 HU air holding three boxes of 500 HU "bone":
// a big one in the middle (16 x 16 x 10 voxels), a small one away from it (3 x 3 x 2) and one
// cut by the scan's border at i = 0 (4 x 4 x 4).
Inv3Project three_boxes() {
  Inv3Project p;
  Volume& v = p.ct;
  v.dims = {40, 40, 30};
  v.spacing_mm = {1.0, 1.0, 2.0};
  v.voxels.assign(v.count(), -1000);
  const auto box = [&v](int i0, int i1, int j0, int j1, int k0, int k1) {
    for (int k = k0; k <= k1; ++k)
      for (int j = j0; j <= j1; ++j)
        for (int i = i0; i <= i1; ++i) v.voxels[v.index(i, j, k)] = 500;
  };
  box(12, 27, 12, 27, 10, 19);
  box(32, 34, 32, 34, 3, 4);
  box(0, 3, 2, 5, 20, 23);
  p.name = "three boxes";
  return p;
}

std::size_t pieces_of(const mesh::TriMesh& m) { return mesh::check(m).components; }

VolumeSource iso(float hu) {
  VolumeSource s;
  s.kind = SourceKind::isosurface;
  s.threshold_hu = hu;
  return s;
}

TEST(VolumeSource, IsosurfaceAtAThresholdIsClosedAndInThePatientFrame) {
  const Inv3Project p = three_boxes();
  PieceReport report;
  auto m = load_volume_source(p, iso(0.0f), "boxes.inv3", &report);
  ASSERT_TRUE(m.ok()) << m.error().message();
  const mesh::MeshReport r = mesh::check(*m);
  EXPECT_EQ(r.components, 3u);
  EXPECT_TRUE(r.closed && r.manifold && r.oriented) << mesh::describe(r);
  // 16*16*20 + 3*3*4 + 4*4*8 mm³ of boxes; the surface cuts half-way between voxel centres.
  EXPECT_NEAR(r.volume_mm3, 5120.0 + 36.0 + 128.0, 0.25 * (5120.0 + 36.0 + 128.0));
  EXPECT_EQ(report.found, 0u) << "no filter asked, none run";
  // Patient frame: centred on the CT box.
  const mesh::Box3 b = mesh::bounds(*m);
  EXPECT_LT(b.min[2], -10.0f);
  EXPECT_GT(b.max[2], 5.0f);
  EXPECT_EQ(m->source, "boxes.inv3#0HU");
}

TEST(VolumeSource, PieceFiltersKeepLargestDropBorderAndSmall) {
  const Inv3Project p = three_boxes();
  VolumeSource s = iso(0.0f);
  PieceReport report;

  s.pieces.keep_largest = true;
  auto largest = load_volume_source(p, s, "boxes.inv3", &report);
  ASSERT_TRUE(largest.ok()) << largest.error().message();
  EXPECT_EQ(pieces_of(*largest), 1u);
  EXPECT_EQ(report.found, 3u);
  EXPECT_EQ(report.dropped, 2u);
  EXPECT_GT(mesh::check(*largest).volume_mm3, 4000.0);

  s.pieces = {};
  s.pieces.drop_border = true;
  auto inside = load_volume_source(p, s, "boxes.inv3", &report);
  ASSERT_TRUE(inside.ok());
  EXPECT_EQ(pieces_of(*inside), 2u);
  EXPECT_EQ(report.dropped, 1u);
  EXPECT_GT(mesh::bounds(*inside).min[0], mesh::bounds(*largest).min[0] - 10.0f) << "the border box is gone";

  s.pieces = {};
  s.pieces.min_volume_mm3 = 80.0;  // between the small box (≈ 36 mm³) and the border box (≈ 128)
  auto big = load_volume_source(p, s, "boxes.inv3", &report);
  ASSERT_TRUE(big.ok());
  EXPECT_EQ(pieces_of(*big), 2u);
  EXPECT_EQ(report.dropped, 1u);

  // The body is the largest region >= 0 HU, the big box: the other two lie outside it.
  s.pieces = {};
  s.pieces.body_hu = 0.0f;
  auto body = load_volume_source(p, s, "boxes.inv3", &report);
  ASSERT_TRUE(body.ok());
  EXPECT_EQ(pieces_of(*body), 1u);
  EXPECT_NEAR(mesh::check(*body).volume_mm3, mesh::check(*largest).volume_mm3, 1e-6);

  // Everything dropped is a clear error, not an empty layer.
  s.pieces = {};
  s.pieces.min_volume_mm3 = 1e9;
  auto none = load_volume_source(p, s, "boxes.inv3");
  ASSERT_FALSE(none.ok());
  EXPECT_NE(none.error().message().find("the piece filter dropped every piece"), std::string::npos) << none.error().message();
}

TEST(VolumeSource, HostileSourcesAreClearErrors) {
  const Inv3Project p = three_boxes();
  for (float hu : {std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity(),
                   -std::numeric_limits<float>::infinity()}) {
    auto m = load_volume_source(p, iso(hu), "boxes.inv3");
    ASSERT_FALSE(m.ok());
    EXPECT_EQ(m.error().kind(), ErrorKind::invalid_input);
    EXPECT_NE(m.error().message().find("not a finite number"), std::string::npos) << m.error().message();
  }
  auto above = load_volume_source(p, iso(3000.0f), "boxes.inv3");
  ASSERT_FALSE(above.ok());
  EXPECT_EQ(above.error().message(), "failed to extract an isosurface at 3000 HU from boxes.inv3: no voxel reaches it");

  VolumeSource stored;
  stored.surface = 2;
  auto missing = load_volume_source(p, stored, "boxes.inv3");
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().message(), "failed to read boxes.inv3:surface_2.vtp: the project has 0 surfaces");

  Inv3Project garbage = p;
  garbage.surface_vtp = {"<VTKFile type=\"PolyData\"><garbage"};
  stored.surface = 0;
  auto bad = load_volume_source(garbage, stored, "boxes.inv3");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message().find("boxes.inv3:surface_0.vtp"), std::string::npos) << bad.error().message();

  Inv3Project empty;
  auto no_ct = load_volume_source(empty, iso(0.0f), "empty.inv3");
  ASSERT_FALSE(no_ct.ok());
  EXPECT_EQ(no_ct.error().message(), "failed to read empty.inv3: the project has no CT volume");

  VolumeSource airways;
  airways.kind = SourceKind::airways;
  auto no_air = load_volume_source(p, airways, "boxes.inv3");
  ASSERT_FALSE(no_air.ok());
  EXPECT_NE(no_air.error().message().find("failed to extract the airways from boxes.inv3"), std::string::npos)
      << no_air.error().message();
}

TEST(VolumeSource, PieceFilterSurvivesNonFinitePositions) {
  const Inv3Project p = three_boxes();
  mesh::TriMesh m;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  m.positions = {{nan, 0, 0}, {1e30f, 0, 0}, {0, 1, 0}};
  m.triangles = {{0, 1, 2}};
  PieceFilter f;
  f.body_hu = 0.0f;
  f.drop_border = true;
  PieceReport report;
  const mesh::TriMesh out = filter_pieces(m, f, p.ct, {1, 1, 1}, {0, 0, 0}, &report);
  EXPECT_TRUE(out.triangles.empty());
  EXPECT_EQ(report.found, 1u);
  EXPECT_EQ(report.dropped, 1u);
}

// The layers of configs/examples/head.toml, from the real project.
TEST(VolumeSource, CraniumBoneSkinAndAirwaysInThePatientFrame) {
  const Inv3Project* p = test::cranium();
  if (p == nullptr) GTEST_SKIP() << test::kCraniumInv3 << " not installed (Debian package invesalius-examples)";
  VolumeSource bone_source;
  bone_source.surface = 0;
  bone_source.pieces.body_hu = -400.0f;
  VolumeSource skin_source = bone_source;
  skin_source.surface = 1;
  VolumeSource air_source;
  air_source.kind = SourceKind::airways;
  PieceReport bone_pieces, skin_pieces;
  AirwayReport air_report;
  auto bone = load_volume_source(*p, bone_source, "Cranium.inv3", &bone_pieces);
  auto skin = load_volume_source(*p, skin_source, "Cranium.inv3", &skin_pieces);
  auto air = load_volume_source(*p, air_source, "Cranium.inv3", nullptr, &air_report);
  ASSERT_TRUE(bone.ok()) << bone.error().message();
  ASSERT_TRUE(skin.ok()) << skin.error().message();
  ASSERT_TRUE(air.ok()) << air.error().message();
  // InVesalius' bone and skin include the head rest: dropped as lying outside the body.
  EXPECT_GE(bone_pieces.dropped, 1u);
  EXPECT_GE(skin_pieces.dropped, 1u);
  EXPECT_GT(skin->triangles.size(), 150000u);
  EXPECT_LT(skin->triangles.size(), 280251u);
  EXPECT_LT(bone->triangles.size(), 399757u);
  const mesh::MeshReport br = mesh::check(*bone), sr = mesh::check(*skin), ar = mesh::check(*air);
  EXPECT_TRUE(br.manifold) << mesh::describe(br);
  EXPECT_TRUE(sr.manifold) << mesh::describe(sr);
  EXPECT_TRUE(ar.closed && ar.manifold && ar.oriented) << mesh::describe(ar);
  EXPECT_GT(ar.volume_mm3, 30e3);
  EXPECT_LT(ar.volume_mm3, 90e3);
  EXPECT_GT(air_report.airway_voxels, 0u);
  // Patient frame: the nose (skin's +y extreme) in front of the bone, the airways inside the skin's box.
  const mesh::Box3 s = mesh::bounds(*skin), b = mesh::bounds(*bone), a = mesh::bounds(*air);
  EXPECT_GT(s.max[1], b.max[1] + 5.0f);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_GE(a.min[i], s.min[i]);
    EXPECT_LE(a.max[i], s.max[i]);
  }
  // Without the filter the head rest stays: the general source knows no head.
  VolumeSource unfiltered;
  unfiltered.surface = 1;
  auto whole = load_volume_source(*p, unfiltered, "Cranium.inv3");
  ASSERT_TRUE(whole.ok());
  EXPECT_GT(whole->triangles.size(), skin->triangles.size());
}

// Our own bone at InVesalius' 226 HU: the largest piece is the skull, about the volume
// InVesalius states for its bone surface (657.7 cm³ for all pieces).
TEST(VolumeSource, CraniumBoneIsosurfaceLargestPiece) {
  const Inv3Project* p = test::cranium();
  if (p == nullptr) GTEST_SKIP() << test::kCraniumInv3 << " not installed (Debian package invesalius-examples)";
  VolumeSource s = iso(226.0f);
  s.pieces.keep_largest = true;
  PieceReport report;
  auto bone = load_volume_source(*p, s, "Cranium.inv3", &report);
  ASSERT_TRUE(bone.ok()) << bone.error().message();
  const mesh::MeshReport r = mesh::check(*bone);
  EXPECT_TRUE(r.closed && r.manifold && r.oriented) << mesh::describe(r);
  EXPECT_EQ(r.components, 1u);
  EXPECT_GT(report.found, 1u);
  EXPECT_GT(r.volume_mm3, 300e3);
  EXPECT_LT(r.volume_mm3, 700e3);
}

}  // namespace
}  // namespace ae::volume
