// SPDX-License-Identifier: GPL-2.0-or-later
// Checks on paper meshes shared by the synthetic and real-data tests, written independently of the
// library's own code: topology from an edge count, enclosure by the solid-angle winding number.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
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

/// Largest angle between the normals of two faces sharing an edge, degrees (a flipped face shows as ~180).
inline double largest_fold_deg(const mesh::TriMesh& m) {
  auto normal = [&](const mesh::Triangle& t) {
    const auto &a = m.positions[t[0]], &b = m.positions[t[1]], &c = m.positions[t[2]];
    const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, w[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    std::array<double, 3> n{u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
    const double l = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    for (double& x : n) x /= l;
    return n;
  };
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::size_t> first;
  double largest = 0;
  for (std::size_t f = 0; f < m.triangles.size(); ++f)
    for (int k = 0; k < 3; ++k) {
      const auto key = std::minmax(m.triangles[f][k], m.triangles[f][(k + 1) % 3]);
      const auto [it, fresh] = first.emplace(key, f);
      if (fresh) continue;
      const auto n1 = normal(m.triangles[it->second]), n2 = normal(m.triangles[f]);
      const double c = std::clamp(n1[0] * n2[0] + n1[1] * n2[1] + n1[2] * n2[2], -1.0, 1.0);
      largest = std::max(largest, std::acos(c) * 180.0 / M_PI);
    }
  return largest;
}

/// Pairs of faces sharing no vertex that intersect (an edge of one crosses the other): a paper that
/// passes through itself cannot be folded. Brute force with a bounding-box filter (test meshes only).
inline std::size_t self_intersections(const mesh::TriMesh& m) {
  using V = std::array<double, 3>;
  auto at = [&](std::uint32_t i) { return V{m.positions[i][0], m.positions[i][1], m.positions[i][2]}; };
  auto sub = [](const V& a, const V& b) { return V{a[0] - b[0], a[1] - b[1], a[2] - b[2]}; };
  auto crs = [](const V& a, const V& b) {
    return V{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
  };
  auto dt = [](const V& a, const V& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; };
  // Segment pq against triangle abc (Moller-Trumbore, strict inside).
  auto hits = [&](const V& p, const V& q, const V& a, const V& b, const V& c) {
    const V d = sub(q, p), e1 = sub(b, a), e2 = sub(c, a), h = crs(d, e2);
    const double det = dt(e1, h);
    if (std::fabs(det) < 1e-12) return false;
    const V s = sub(p, a);
    const double u = dt(s, h) / det;
    if (u <= 0 || u >= 1) return false;
    const V qq = crs(s, e1);
    const double v = dt(d, qq) / det;
    if (v <= 0 || u + v >= 1) return false;
    const double t = dt(e2, qq) / det;
    return t > 0 && t < 1;
  };
  std::vector<mesh::Box3> boxes(m.triangles.size());
  for (std::size_t f = 0; f < m.triangles.size(); ++f)
    for (const auto i : m.triangles[f]) boxes[f].add(m.positions[i]);
  std::size_t n = 0;
  for (std::size_t f = 0; f < m.triangles.size(); ++f)
    for (std::size_t g = f + 1; g < m.triangles.size(); ++g) {
      const auto &tf = m.triangles[f], &tg = m.triangles[g];
      bool shared = false;
      for (const auto i : tf)
        for (const auto j : tg) shared = shared || i == j;
      if (shared) continue;
      const auto &bf = boxes[f], &bg = boxes[g];
      if (bf.max[0] < bg.min[0] || bg.max[0] < bf.min[0] || bf.max[1] < bg.min[1] || bg.max[1] < bf.min[1] ||
          bf.max[2] < bg.min[2] || bg.max[2] < bf.min[2])
        continue;
      bool x = false;
      for (int k = 0; k < 3 && !x; ++k) {
        x = hits(at(tf[k]), at(tf[(k + 1) % 3]), at(tg[0]), at(tg[1]), at(tg[2])) ||
            hits(at(tg[k]), at(tg[(k + 1) % 3]), at(tf[0]), at(tf[1]), at(tf[2]));
      }
      n += x ? 1 : 0;
    }
  return n;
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
