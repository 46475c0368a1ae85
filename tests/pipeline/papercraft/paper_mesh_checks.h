// SPDX-License-Identifier: GPL-2.0-or-later
// Checks on paper meshes shared by the synthetic and real-data tests, written independently of the
// library's own code: topology from an edge count, enclosure by the solid-angle winding number.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <set>
#include <utility>
#include <vector>

#include "pipeline/mesh/check.h"
#include "pipeline/mesh/tri_mesh.h"

namespace ae::papercraft::test {

/// Closed, manifold, outward-oriented, no degenerate triangle, one component, V − E + F = 2.
inline void expect_closed_genus0(const mesh::TriMesh& m) {
  const mesh::MeshReport r = mesh::check(m);
  EXPECT_TRUE(r.closed) << mesh::describe(r);
  EXPECT_TRUE(r.manifold) << mesh::describe(r);
  EXPECT_TRUE(r.oriented) << mesh::describe(r);
  EXPECT_EQ(r.degenerate_triangles, 0u);
  EXPECT_EQ(r.components, 1u);
  std::set<std::pair<std::uint32_t, std::uint32_t>> edges;
  for (const auto& t : m.triangles)
    for (int k = 0; k < 3; ++k) edges.insert(std::minmax(t[k], t[(k + 1) % 3]));
  const auto v = static_cast<long>(r.vertices), e = static_cast<long>(edges.size()),
             f = static_cast<long>(m.triangles.size());
  EXPECT_EQ(v, static_cast<long>(m.positions.size())) << "unused vertices";
  EXPECT_EQ(v - e + f, 2) << "Euler characteristic";
}

inline double angle_deg(const mesh::Vec3f& p, const mesh::Vec3f& q, const mesh::Vec3f& r) {
  const double u[3] = {q[0] - p[0], q[1] - p[1], q[2] - p[2]}, w[3] = {r[0] - p[0], r[1] - p[1], r[2] - p[2]};
  const double d = u[0] * w[0] + u[1] * w[1] + u[2] * w[2];
  const double c[3] = {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
  return std::atan2(std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]), d) * 180.0 / M_PI;
}

inline double smallest_angle_deg(const mesh::TriMesh& m) {
  double s = 180;
  for (const auto& t : m.triangles) {
    const auto &a = m.positions[t[0]], &b = m.positions[t[1]], &c = m.positions[t[2]];
    s = std::min({s, angle_deg(a, b, c), angle_deg(b, c, a), angle_deg(c, a, b)});
  }
  return s;
}

/// Generalised winding number (sum of signed solid angles / 4π, van Oosterom and Strackee).
inline double winding(const mesh::TriMesh& m, const mesh::Vec3f& p) {
  double total = 0;
  for (const auto& t : m.triangles) {
    double a[3], b[3], c[3];
    for (int i = 0; i < 3; ++i) {
      a[i] = static_cast<double>(m.positions[t[0]][i]) - p[i];
      b[i] = static_cast<double>(m.positions[t[1]][i]) - p[i];
      c[i] = static_cast<double>(m.positions[t[2]][i]) - p[i];
    }
    const double la = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
    const double lb = std::sqrt(b[0] * b[0] + b[1] * b[1] + b[2] * b[2]);
    const double lc = std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
    const double det =
        a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (b[0] * c[1] - b[1] * c[0]);
    const double ab = a[0] * b[0] + a[1] * b[1] + a[2] * b[2], bc = b[0] * c[0] + b[1] * c[1] + b[2] * c[2],
                 ca = c[0] * a[0] + c[1] * a[1] + c[2] * a[2];
    total += 2 * std::atan2(det, la * lb * lc + ab * lc + bc * la + ca * lb);
  }
  return total / (4 * M_PI);
}

/// How many of the points are not inside `paper` (winding number below 1/2).
inline std::size_t count_outside(const mesh::TriMesh& paper, const std::vector<const mesh::TriMesh*>& meshes) {
  std::size_t n = 0;
  for (const auto* m : meshes)
    for (const auto& p : m->positions)
      if (winding(paper, p) < 0.5) ++n;
  return n;
}

}  // namespace ae::papercraft::test
