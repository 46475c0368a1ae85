// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/volume/patient_frame.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "pipeline/mesh/read_vtp.h"
#include "pipeline/volume/airways.h"
#include "pipeline/volume/isosurface.h"
#include "tests/pipeline/volume/cranium.h"
#include "tests/pipeline/volume/mesh_topology.h"
#include "tests/support/shared_data.h"

namespace ae::volume {
namespace {

TEST(VolumePatientFrame, MirrorReversesWindingAndKeepsOutward) {
  mesh::TriMesh tet;
  tet.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  tet.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  ASSERT_GT(test::topology(tet).volume_mm3, 0.0);
  Affine mirror;
  mirror.m[0] = -1.0;
  EXPECT_LT(mirror.det3(), 0.0);
  const mesh::TriMesh m = to_patient_frame(tet, mirror);
  EXPECT_EQ(m.positions[1], (mesh::Vec3f{-1, 0, 0}));
  EXPECT_NEAR(test::topology(m).volume_mm3, 1.0 / 6.0, 1e-6);
  Affine rot;  // 180 degrees about z: no reversal
  rot.m[0] = -1.0;
  rot.m[5] = -1.0;
  const mesh::TriMesh r = to_patient_frame(tet, rot);
  EXPECT_EQ(r.triangles, tet.triangles);
  EXPECT_NEAR(test::topology(r).volume_mm3, 1.0 / 6.0, 1e-6);
}

TEST(VolumePatientFrame, ComposesAndCentres) {
  Inv3Project p;
  p.ct.dims = {11, 21, 5};
  p.ct.spacing_mm = {1.0, 0.5, 2.0};
  const Affine g = patient_from_grid(p);
  EXPECT_LT(g.det3(), 0.0);  // grid -> RAS mirrors
  EXPECT_GT(patient_from_inv3(p).det3(), 0.0);
  // The centre voxel maps to the origin; +i goes left (-x), +j anterior (+y), +k superior (+z).
  const auto c = g.apply(std::array<double, 3>{5.0, 5.0, 4.0});
  EXPECT_NEAR(c[0], 0.0, 1e-12);
  EXPECT_NEAR(c[1], 0.0, 1e-12);
  EXPECT_NEAR(c[2], 0.0, 1e-12);
  const auto e = g.apply(std::array<double, 3>{6.0, 5.5, 6.0});
  EXPECT_NEAR(e[0], -1.0, 1e-12);
  EXPECT_NEAR(e[1], 0.5, 1e-12);
  EXPECT_NEAR(e[2], 2.0, 1e-12);
}

// Trilinear HU at a grid-frame point (mm), clamped to the volume.
double sample(const Volume& v, const mesh::Vec3f& p) {
  std::array<double, 3> f{};
  std::array<int, 3> i0{};
  for (std::size_t a = 0; a < 3; ++a) {
    const double u = std::clamp(static_cast<double>(p[a]) / v.spacing_mm[a], 0.0, v.dims[a] - 1.001);
    i0[a] = static_cast<int>(u);
    f[a] = u - i0[a];
  }
  double s = 0.0;
  for (int c = 0; c < 8; ++c) {
    const int di = c & 1, dj = (c >> 1) & 1, dk = (c >> 2) & 1;
    const double w = (di ? f[0] : 1 - f[0]) * (dj ? f[1] : 1 - f[1]) * (dk ? f[2] : 1 - f[2]);
    s += w * v.voxels[v.index(i0[0] + di, i0[1] + dj, i0[2] + dk)];
  }
  return s;
}

double median_hu(const Volume& v, const mesh::TriMesh& m, const Affine& grid_from_vtp) {
  std::vector<double> hu;
  for (std::size_t n = 0; n < m.positions.size(); n += 37) hu.push_back(sample(v, grid_from_vtp.apply(m.positions[n])));
  if (hu.empty()) return 0.0;
  std::nth_element(hu.begin(), hu.begin() + static_cast<std::ptrdiff_t>(hu.size() / 2), hu.end());
  return hu[hu.size() / 2];
}

TEST(VolumePatientFrame, CraniumGridToInv3MatchesTheSavedBoneSurface) {
  AE_SKIP_UNLESS_EXISTS(test::cranium_path());
  const Inv3Project* p = test::cranium();
  ASSERT_NE(p, nullptr);
  const mesh::TriMesh iso = to_patient_frame(isosurface(p->ct, 226.0f), inv3_from_grid(p->ct));
  auto vtp = mesh::read_vtp_buffer(p->surface_vtp[0], "surface_0.vtp");
  ASSERT_TRUE(vtp.ok()) << vtp.error().message();
  const mesh::Box3 a = mesh::bounds(iso);
  const mesh::Box3 b = mesh::bounds(*vtp);
  // x and y agree to a voxel; z too at the top, while our isosurface closes the bottom
  // half a slice beyond the scan (padding).
  for (std::size_t ax = 0; ax < 2; ++ax) {
    EXPECT_NEAR(a.min[ax], b.min[ax], 1.0) << "axis " << ax;
    EXPECT_NEAR(a.max[ax], b.max[ax], 1.0) << "axis " << ax;
  }
  EXPECT_NEAR(a.max[2], b.max[2], 1.0);
  EXPECT_NEAR(a.min[2], b.min[2], 1.6);

  // The CT sampled at the saved surface's vertices is at InVesalius' bone threshold (226 HU,
  // mask_0's lower bound) under our rule (observed quartiles 222, 231, 246 HU), and far from it
  // under the alternatives (medians: rows shifted instead of flipped 22, x mirrored 64,
  // z mirrored 24 HU).
  const Affine ours = inv3_from_grid(p->ct);
  EXPECT_NEAR(median_hu(p->ct, *vtp, ours), 226.0, 30.0);
  Affine shifted;  // y_grid = y_vtp + (ny - 1) * sy
  shifted.m[7] = (p->ct.dims[1] - 1) * p->ct.spacing_mm[1];
  Affine x_mirrored = ours;
  x_mirrored.m[0] = -1.0;
  x_mirrored.m[3] = (p->ct.dims[0] - 1) * p->ct.spacing_mm[0];
  Affine z_mirrored = ours;
  z_mirrored.m[10] = -1.0;
  z_mirrored.m[11] = (p->ct.dims[2] - 1) * p->ct.spacing_mm[2];
  for (const Affine& other : {shifted, x_mirrored, z_mirrored}) {
    const double median = median_hu(p->ct, *vtp, other);
    EXPECT_GT(std::abs(median - 226.0), 120.0) << "median " << median;
  }
}

TEST(VolumePatientFrame, CraniumNoseIsAnteriorAndSkullTopSuperior) {
  AE_SKIP_UNLESS_EXISTS(test::cranium_path());
  const Inv3Project* p = test::cranium();
  ASSERT_NE(p, nullptr);
  auto skin = mesh::read_vtp_buffer(p->surface_vtp[1], "surface_1.vtp");
  ASSERT_TRUE(skin.ok()) << skin.error().message();
  const mesh::TriMesh s = to_patient_frame(std::move(skin).value(), patient_from_inv3(*p));
  const mesh::Box3 box = mesh::bounds(s);
  // The nose: the skin's most anterior point, on the midline, in the lower half of the scan.
  const auto nose = *std::max_element(s.positions.begin(), s.positions.end(),
                                      [](const mesh::Vec3f& u, const mesh::Vec3f& w) { return u[1] < w[1]; });
  EXPECT_GT(nose[1], 90.0f);
  EXPECT_LT(std::abs(nose[0] - 0.5f * (box.min[0] + box.max[0])), 15.0f);
  EXPECT_LT(nose[2], 0.0f);
  // Behind the head only the head rest; the face side reaches further from the centre.
  EXPECT_GT(box.max[1], -box.min[1] - 15.0f);

  // Superior: the head narrows towards +z (skull cap), and the teeth (> 1500 HU) sit at -z.
  const Affine g = patient_from_grid(*p);
  const Volume& v = p->ct;
  double teeth_z = 0.0;
  std::size_t teeth = 0;
  std::vector<std::size_t> tissue(static_cast<std::size_t>(v.dims[2]), 0);
  for (int k = 0; k < v.dims[2]; ++k)
    for (int j = 0; j < v.dims[1]; ++j)
      for (int i = 0; i < v.dims[0]; ++i) {
        const std::int16_t hu = v.voxels[v.index(i, j, k)];
        if (hu > -400) ++tissue[static_cast<std::size_t>(k)];
        if (hu > 1500) {
          teeth_z += g.apply(std::array<double, 3>{i * v.spacing_mm[0], j * v.spacing_mm[1], k * v.spacing_mm[2]})[2];
          ++teeth;
        }
      }
  ASSERT_GT(teeth, 100u);
  EXPECT_LT(teeth_z / static_cast<double>(teeth), -30.0);
  const std::size_t top = tissue[static_cast<std::size_t>(v.dims[2] - 8)];
  const std::size_t middle = tissue[static_cast<std::size_t>(v.dims[2] / 2)];
  EXPECT_LT(static_cast<double>(top), 0.7 * static_cast<double>(middle));

  // The airways lie anterior and inferior of the centre.
  auto air = extract_airways(v);
  ASSERT_TRUE(air.ok()) << air.error().message();
  const mesh::Box3 a = mesh::bounds(to_patient_frame(std::move(air).value(), g));
  EXPECT_GT(0.5f * (a.min[1] + a.max[1]), 20.0f);
  EXPECT_LT(0.5f * (a.min[2] + a.max[2]), 0.0f);
}

}  // namespace
}  // namespace ae::volume
