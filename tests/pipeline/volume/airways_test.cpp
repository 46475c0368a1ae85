// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/volume/airways.h"

#include <gtest/gtest.h>

#include <cmath>

#include "pipeline/mesh/check.h"
#include "pipeline/mesh/read_vtp.h"
#include "pipeline/volume/patient_frame.h"
#include "tests/pipeline/volume/cranium.h"
#include "tests/pipeline/volume/mesh_topology.h"
#include "tests/support/shared_data.h"

namespace ae::volume {
namespace {

// A phantom "head" on a "table": an ellipsoid of tissue (40 HU) holding an air-filled
// "nasal cavity" box that opens downwards through a "nostril" channel to the outside air,
// a "sinus" beside it behind a 1-voxel septum, and a far "mastoid" pocket; a slab of table
// below the head with an air gap; -1000 HU air around.
Volume phantom() {
  Volume v;
  v.dims = {60, 60, 50};
  v.spacing_mm = {1.0, 1.0, 1.5};
  v.voxels.assign(v.count(), -1000);
  for (int k = 0; k < 50; ++k)
    for (int j = 0; j < 60; ++j)
      for (int i = 0; i < 60; ++i) {
        const double x = (i - 30) / 24.0, y = (j - 30) / 22.0, z = (k - 25) / 20.0;
        if (x * x + y * y + z * z <= 1.0) v.voxels[v.index(i, j, k)] = 40;
        if (j >= 56 && j <= 58) v.voxels[v.index(i, j, k)] = 200;  // table, 3 voxels under an air gap
      }
  const auto air = [&v](int i0, int i1, int j0, int j1, int k0, int k1) {
    for (int k = k0; k <= k1; ++k)
      for (int j = j0; j <= j1; ++j)
        for (int i = i0; i <= i1; ++i) v.voxels[v.index(i, j, k)] = -950;
  };
  air(26, 33, 18, 30, 15, 32);   // cavity: 8 x 13 x 18 voxels
  air(29, 30, 22, 23, 0, 15);    // nostril channel down to the bottom of the scan... and out
  air(35, 40, 20, 28, 20, 28);   // sinus beside the cavity behind a septum at i = 34
  air(8, 11, 28, 31, 24, 27);    // mastoid pocket, far lateral
  return v;
}

TEST(VolumeAirways, PhantomKeepsCavityAndSinusNotOutsideOrFarPocket) {
  const Volume v = phantom();
  AirwayReport report;
  AirwayOptions options;
  options.min_component_mm3 = 50.0;
  auto mask = airway_mask(v, options, &report);
  ASSERT_TRUE(mask.ok()) << mask.error().message();
  const auto in = [&](int i, int j, int k) { return mask->in[v.index(i, j, k)] != 0; };
  EXPECT_TRUE(in(30, 25, 25));   // cavity
  EXPECT_TRUE(in(37, 24, 24));   // sinus (within attach_within_mm of the cavity)
  EXPECT_FALSE(in(10, 30, 25));  // mastoid pocket: inside air but far from the airway
  EXPECT_FALSE(in(2, 2, 25));    // outside air
  EXPECT_FALSE(in(30, 55, 25));  // air gap between head and table
  EXPECT_FALSE(in(30, 25, 34));  // tissue
  EXPECT_EQ(report.component_mm3.size(), 2u);
  EXPECT_EQ(report.components_dropped_far, 1u);
  // cavity 8*13*18 + channel 2*2*8 (slices 7..14: below slice 7 the channel has left the
  // ellipsoid, so it is outside air) + sinus 6*9*9 voxels of 1.5 mm³
  EXPECT_TRUE(in(29, 22, 7));
  EXPECT_FALSE(in(29, 22, 6));
  EXPECT_DOUBLE_EQ(report.airway_mm3, (8 * 13 * 18 + 2 * 2 * 8 + 6 * 9 * 9) * 1.5);

  AirwayOptions all = options;
  all.attach_within_mm = -1.0;
  AirwayReport report_all;
  ASSERT_TRUE(airway_mask(v, all, &report_all).ok());
  EXPECT_EQ(report_all.component_mm3.size(), 3u);
}

TEST(VolumeAirways, PhantomSurfaceIsClosed) {
  AirwayOptions options;
  options.min_component_mm3 = 50.0;
  auto m = extract_airways(phantom(), options);
  ASSERT_TRUE(m.ok()) << m.error().message();
  const auto topo = test::topology(*m);
  EXPECT_TRUE(topo.closed_manifold());
  EXPECT_GT(topo.volume_mm3, 0.0);
}

TEST(VolumeAirways, NoInsideAirIsAnError) {
  Volume v;
  v.dims = {10, 10, 10};
  v.voxels.assign(v.count(), -1000);
  for (int k = 2; k < 8; ++k)
    for (int j = 2; j < 8; ++j)
      for (int i = 2; i < 8; ++i) v.voxels[v.index(i, j, k)] = 50;
  auto m = extract_airways(v);
  ASSERT_FALSE(m.ok());
  EXPECT_NE(m.error().message().find("failed to find the airways: no air inside the head"), std::string::npos)
      << m.error().message();
  v.voxels.assign(v.count(), -1000);
  auto none = extract_airways(v);
  ASSERT_FALSE(none.ok());
  EXPECT_NE(none.error().message().find("no tissue above"), std::string::npos);
}

// Observed on Cranium.inv3 (defaults): 40,610 voxels = 55.8 cm³ in 6 components (50.1 cm³ for
// nasal cavity + nasopharynx + maxillary, ethmoid, sphenoid and frontal sinuses; 4.0 cm³ for one
// maxillary sinus behind its septum; small cells). Plausible: an adult's nasal cavity holds
// some 15-25 cm³, the maxillary sinuses about 15 cm³ each, frontal and sphenoid sinuses a few
// cm³ each, and the scan stops at the upper teeth, so little pharynx is included.
TEST(VolumeAirways, CraniumAirwaysAreClosedPlausibleAndInsideTheSkin) {
  AE_SKIP_UNLESS_EXISTS(test::cranium_path());
  const Inv3Project* p = test::cranium();
  ASSERT_NE(p, nullptr);
  AirwayReport report;
  auto m = extract_airways(p->ct, {}, &report);
  ASSERT_TRUE(m.ok()) << m.error().message();
  const auto r = mesh::check(*m);
  EXPECT_TRUE(r.closed) << mesh::describe(r);
  EXPECT_TRUE(r.manifold);
  EXPECT_TRUE(r.oriented);
  EXPECT_GT(report.airway_mm3, 30e3);
  EXPECT_LT(report.airway_mm3, 90e3);
  EXPECT_GT(r.volume_mm3, 0.8 * report.airway_mm3);
  EXPECT_LT(r.volume_mm3, 1.2 * report.airway_mm3);
  EXPECT_GT(report.components_dropped_far, 0u) << "the mastoid air cells should be left out";

  // Inside the box of InVesalius' skin surface (surface_1.vtp), brought into the grid frame
  // (inv3_from_grid is its own inverse: it negates y).
  auto skin = mesh::read_vtp_buffer(p->surface_vtp[1], "surface_1.vtp");
  ASSERT_TRUE(skin.ok()) << skin.error().message();
  const mesh::Box3 skin_box = mesh::bounds(to_patient_frame(std::move(skin).value(), inv3_from_grid(p->ct)));
  const mesh::Box3 air = mesh::bounds(*m);
  for (std::size_t a = 0; a < 3; ++a) {
    EXPECT_GE(air.min[a], skin_box.min[a]) << "axis " << a;
    EXPECT_LE(air.max[a], skin_box.max[a]) << "axis " << a;
  }
  // The airways fill a small part of the head, around the midline.
  const double mid_x = 0.5 * (p->ct.dims[0] - 1) * p->ct.spacing_mm[0];
  EXPECT_NEAR(0.5 * (air.min[0] + air.max[0]), mid_x, 20.0);
}

}  // namespace
}  // namespace ae::volume
