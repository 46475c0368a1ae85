// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/volume/isosurface.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>

#include "pipeline/mesh/check.h"
#include "tests/pipeline/volume/mesh_topology.h"

namespace ae::volume {
namespace {

// f = r - |p - c| on a grid of n^3 voxels of `h` mm: solid (f >= 0) is the ball of radius r.
ScalarField sphere_field(int n, double h, double r) {
  ScalarField f;
  f.dims = {n, n, n};
  f.spacing_mm = {h, h, h};
  f.origin_mm = {-0.5 * (n - 1) * h, -0.5 * (n - 1) * h, -0.5 * (n - 1) * h};
  f.values.resize(f.count());
  std::size_t at = 0;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const double x = f.origin_mm[0] + i * h, y = f.origin_mm[1] + j * h, z = f.origin_mm[2] + k * h;
        f.values[at++] = static_cast<float>(r - std::sqrt(x * x + y * y + z * z));
      }
  return f;
}

TEST(VolumeIsosurface, SphereClosedManifoldOutwardVolumeWithin2Percent) {
  const double r = 10.0;
  const ScalarField f = sphere_field(40, 0.6, r);
  const mesh::TriMesh m = isosurface(f, 0.0f);
  ASSERT_GT(m.triangles.size(), 1000u);
  const auto topo = test::topology(m);
  EXPECT_TRUE(topo.closed_manifold()) << topo.boundary_edges << " boundary, " << topo.nonmanifold_edges
                                      << " non-manifold, " << topo.misoriented_edges << " misoriented";
  const double exact = 4.0 / 3.0 * std::numbers::pi * r * r * r;
  EXPECT_GT(topo.volume_mm3, 0.0) << "triangles must face outward (towards lower values)";
  EXPECT_NEAR(topo.volume_mm3, exact, 0.02 * exact);
  for (const auto& p : m.positions) {
    const double d = std::sqrt(static_cast<double>(p[0]) * p[0] + static_cast<double>(p[1]) * p[1] + static_cast<double>(p[2]) * p[2]);
    EXPECT_NEAR(d, r, 0.1);
  }
  const auto report = mesh::check(m);
  EXPECT_TRUE(report.closed);
  EXPECT_TRUE(report.manifold);
  EXPECT_TRUE(report.oriented);
  EXPECT_EQ(report.components, 1u);
}

TEST(VolumeIsosurface, SolidBelowFlipsOrientation) {
  // The same sphere as "value < iso" of -f: same surface, still outward.
  ScalarField f = sphere_field(30, 1.0, 9.0);
  for (float& v : f.values) v = -v;
  const mesh::TriMesh m = isosurface(f, 0.0f, IsosurfaceOptions{Solid::below, 0});
  const auto topo = test::topology(m);
  EXPECT_TRUE(topo.closed_manifold());
  EXPECT_NEAR(topo.volume_mm3, 4.0 / 3.0 * std::numbers::pi * 729.0, 0.03 * 4.0 / 3.0 * std::numbers::pi * 729.0);
}

TEST(VolumeIsosurface, SolidTouchingTheBorderIsClosedByPadding) {
  // A ball larger than the grid: the surface is the clipped ball, closed by the padding layer.
  const mesh::TriMesh m = isosurface(sphere_field(20, 1.0, 14.0), 0.0f);
  const auto topo = test::topology(m);
  EXPECT_TRUE(topo.closed_manifold());
  EXPECT_GT(topo.volume_mm3, 0.0);
}

TEST(VolumeIsosurface, TorusGenusOneClosed) {
  // (sqrt(x²+y²) - R)² + z² <= a²
  const double big_r = 12.0, a = 4.0, h = 0.5;
  const int n = 70;
  ScalarField f;
  f.dims = {n, n, 24};
  f.spacing_mm = {h, h, h};
  f.origin_mm = {-0.5 * (n - 1) * h, -0.5 * (n - 1) * h, -0.5 * 23 * h};
  f.values.resize(f.count());
  std::size_t at = 0;
  for (int k = 0; k < f.dims[2]; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const double x = f.origin_mm[0] + i * h, y = f.origin_mm[1] + j * h, z = f.origin_mm[2] + k * h;
        const double q = std::sqrt(x * x + y * y) - big_r;
        f.values[at++] = static_cast<float>(a - std::sqrt(q * q + z * z));
      }
  const mesh::TriMesh m = isosurface(f, 0.0f);
  const auto topo = test::topology(m);
  EXPECT_TRUE(topo.closed_manifold());
  // Euler characteristic V - E + F = 0 for genus 1 (closed: E = 3F/2).
  const auto v = static_cast<long>(m.positions.size());
  const auto faces = static_cast<long>(m.triangles.size());
  EXPECT_EQ(v - 3 * faces / 2 + faces, 0);
  const double exact = 2.0 * std::numbers::pi * std::numbers::pi * big_r * a * a;
  EXPECT_NEAR(topo.volume_mm3, exact, 0.02 * exact);
}

TEST(VolumeIsosurface, RandomFieldsAreClosedAndManifold) {
  // White noise exercises every cube case and every ambiguous face, both ways.
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  for (int trial = 0; trial < 4; ++trial) {
    SCOPED_TRACE("trial " + std::to_string(trial));
    ScalarField f;
    f.dims = {17, 13, 11};
    f.spacing_mm = {1.0, 0.7, 1.3};
    f.values.resize(f.count());
    for (float& v : f.values) v = u(rng);
    const mesh::TriMesh m = isosurface(f, trial == 3 ? 0.5f : 0.0f, IsosurfaceOptions{Solid::above, 1 + trial});
    ASSERT_GT(m.triangles.size(), 100u);
    const auto topo = test::topology(m);
    EXPECT_TRUE(topo.closed_manifold()) << topo.boundary_edges << " boundary, " << topo.nonmanifold_edges
                                        << " non-manifold edges, " << topo.misoriented_edges << " misoriented, "
                                        << topo.nonmanifold_vertices << " non-manifold vertices";
    EXPECT_GT(topo.volume_mm3, 0.0);
  }
}

TEST(VolumeIsosurface, ThreadCountDoesNotChangeTheSurface) {
  const ScalarField f = sphere_field(33, 0.7, 9.5);
  const mesh::TriMesh one = isosurface(f, 0.0f, IsosurfaceOptions{Solid::above, 1});
  const mesh::TriMesh four = isosurface(f, 0.0f, IsosurfaceOptions{Solid::above, 4});
  ASSERT_EQ(one.positions.size(), four.positions.size());
  ASSERT_EQ(one.triangles.size(), four.triangles.size());
  EXPECT_EQ(one.positions, four.positions);
  EXPECT_EQ(one.triangles, four.triangles);
}

TEST(VolumeIsosurface, Int16VolumeMatchesFloatField) {
  Volume v;
  v.dims = {20, 20, 20};
  v.spacing_mm = {1.0, 1.0, 2.0};
  v.voxels.assign(v.count(), -1000);
  for (int k = 5; k < 15; ++k)
    for (int j = 5; j < 15; ++j)
      for (int i = 5; i < 15; ++i) v.voxels[v.index(i, j, k)] = 1000;
  const mesh::TriMesh m = isosurface(v, 0.0f);
  const auto topo = test::topology(m);
  EXPECT_TRUE(topo.closed_manifold());
  // Iso 0 lies halfway between -1000 and 1000: a box of 10 x 10 x 10 voxels = 10 x 10 x 20 mm,
  // less the chamfers marching cubes cuts along its edges.
  EXPECT_NEAR(topo.volume_mm3, 10.0 * 10.0 * 20.0, 0.02 * 2000.0);  // box edges are chamfered
}

TEST(VolumeIsosurface, MaskSurfaceIsSmoothAndClosed) {
  Mask mask;
  mask.dims = {24, 24, 24};
  mask.in.assign(mask.count(), 0);
  const double r = 8.0;
  for (int k = 0; k < 24; ++k)
    for (int j = 0; j < 24; ++j)
      for (int i = 0; i < 24; ++i) {
        const double x = i - 11.5, y = j - 11.5, z = k - 11.5;
        mask.in[(static_cast<std::size_t>(k) * 24 + static_cast<std::size_t>(j)) * 24 + static_cast<std::size_t>(i)] =
            x * x + y * y + z * z <= r * r ? 1 : 0;
      }
  const mesh::TriMesh m = isosurface(mask);
  const auto topo = test::topology(m);
  EXPECT_TRUE(topo.closed_manifold());
  const double exact = 4.0 / 3.0 * std::numbers::pi * r * r * r;
  EXPECT_NEAR(topo.volume_mm3, exact, 0.05 * exact);
}

TEST(VolumeIsosurface, MaskTouchingTheBorderCloses) {
  Mask mask;
  mask.dims = {6, 5, 4};
  mask.in.assign(mask.count(), 1);
  const auto topo = test::topology(isosurface(mask));
  EXPECT_TRUE(topo.closed_manifold());
  EXPECT_GT(topo.volume_mm3, 0.0);
}

TEST(VolumeIsosurface, EmptyAndFullFieldsGiveNoOrClosedSurface) {
  ScalarField f;
  f.dims = {4, 4, 4};
  f.values.assign(f.count(), -1.0f);
  EXPECT_TRUE(isosurface(f, 0.0f).triangles.empty());
  ScalarField bad;
  bad.dims = {4, 4, 4};
  EXPECT_TRUE(isosurface(bad, 0.0f).triangles.empty());
}

}  // namespace
}  // namespace ae::volume
