// SPDX-License-Identifier: GPL-2.0-or-later
// Small closed test meshes for the unfolder tests: tetrahedron, box, L-shaped prism (non-convex),
// star-shaped icosphere (non-convex), torus (genus 1).
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <utility>
#include <vector>

#include "pipeline/mesh/tri_mesh.h"
#include "tests/support/icosphere.h"

namespace ae::test {

inline mesh::TriMesh tetrahedron(float size = 40) {
  mesh::TriMesh m;
  m.positions = {{0, 0, 0}, {size, 0, 0}, {0, size, 0}, {0, 0, size}};
  m.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  m.source = "tetrahedron";
  return m;
}

/// A simple polygon (counter-clockwise in x-y) extruded from z = 0 to z = height; each cap a fan
/// from cap vertex `fan_from` (which must see the whole polygon), each side two triangles.
inline mesh::TriMesh prism(const std::vector<std::array<float, 2>>& polygon, float height, std::size_t fan_from = 0) {
  mesh::TriMesh m;
  const auto n = static_cast<std::uint32_t>(polygon.size());
  for (const auto& p : polygon) m.positions.push_back({p[0], p[1], 0});
  for (const auto& p : polygon) m.positions.push_back({p[0], p[1], height});
  for (std::uint32_t k = 1; k + 1 < n; ++k) {
    const auto a = static_cast<std::uint32_t>(fan_from), b = (a + k) % n, c = (a + k + 1) % n;
    m.triangles.push_back({a + n, b + n, c + n});  // top, seen from +z
    m.triangles.push_back({a, c, b});              // bottom, seen from -z
  }
  for (std::uint32_t i = 0; i < n; ++i) {
    const std::uint32_t j = (i + 1) % n;
    m.triangles.push_back({i, j, j + n});
    m.triangles.push_back({i, j + n, i + n});
  }
  m.source = "prism";
  return m;
}

inline mesh::TriMesh cube(float size = 40) { return prism({{0, 0}, {size, 0}, {size, size}, {0, size}}, size); }

/// The non-convex L: a 60 x 60 mm square less its 40 x 40 corner, 30 mm high (the fan starts at
/// the reflex corner).
inline mesh::TriMesh l_box() { return prism({{0, 0}, {60, 0}, {60, 20}, {20, 20}, {20, 60}, {0, 60}}, 30, 3); }

/// An icosphere whose radius swings between 35 and 50 mm with the longitude and latitude: ridges and
/// concave valleys, still star-shaped (so never self-intersecting).
inline mesh::TriMesh star_sphere(int level) {
  mesh::TriMesh m = icosphere(level, 1.0);
  for (auto& p : m.positions) {
    const double x = p[0], y = p[1], z = p[2];
    const double r = 50 * (0.85 + 0.15 * std::cos(5 * std::atan2(y, x)) * std::cos(3 * z));
    p = {static_cast<float>(x * r), static_cast<float>(y * r), static_cast<float>(z * r)};
  }
  m.source = "star sphere";
  return m;
}

/// Every triangle split into four at its edge midpoints, `levels` times (12 · 4^k faces from a box).
inline mesh::TriMesh subdivided(mesh::TriMesh m, int levels) {
  for (int l = 0; l < levels; ++l) {
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> mid;
    auto midpoint = [&](std::uint32_t a, std::uint32_t b) {
      const auto key = std::minmax(a, b);
      if (auto it = mid.find(key); it != mid.end()) return it->second;
      const auto& p = m.positions[a];
      const auto& q = m.positions[b];
      m.positions.push_back({(p[0] + q[0]) / 2, (p[1] + q[1]) / 2, (p[2] + q[2]) / 2});
      return mid[key] = static_cast<std::uint32_t>(m.positions.size() - 1);
    };
    std::vector<mesh::Triangle> next;
    for (const auto& t : m.triangles) {
      const std::uint32_t a = midpoint(t[0], t[1]), b = midpoint(t[1], t[2]), c = midpoint(t[2], t[0]);
      next.push_back({t[0], a, c});
      next.push_back({t[1], b, a});
      next.push_back({t[2], c, b});
      next.push_back({a, b, c});
    }
    m.triangles.swap(next);
  }
  return m;
}

/// A paper-mesh-like shape: a box subdivided `levels` times, its vertices pushed onto an ellipsoid
/// (semi-axes 60, 45, 90 mm) around its centre, as a shrink-wrap would leave it.
inline mesh::TriMesh wrapped_box(int levels) {
  mesh::TriMesh m = subdivided(prism({{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}, 2), levels);
  for (auto& p : m.positions) {
    const double x = p[0], y = p[1], z = p[2] - 1.0, l = std::sqrt(x * x + y * y + z * z);
    p = {static_cast<float>(60 * x / l), static_cast<float>(45 * y / l), static_cast<float>(90 * z / l)};
  }
  m.source = "wrapped box";
  return m;
}

/// A torus of n x k quads (genus 1), consistently oriented.
inline mesh::TriMesh torus(std::uint32_t n = 12, std::uint32_t k = 8) {
  mesh::TriMesh m;
  for (std::uint32_t i = 0; i < n; ++i)
    for (std::uint32_t j = 0; j < k; ++j) {
      const double u = 2 * M_PI * i / n, v = 2 * M_PI * j / k;
      m.positions.push_back({static_cast<float>((40 + 15 * std::cos(v)) * std::cos(u)),
                             static_cast<float>((40 + 15 * std::cos(v)) * std::sin(u)),
                             static_cast<float>(15 * std::sin(v))});
    }
  auto id = [&](std::uint32_t i, std::uint32_t j) { return (i % n) * k + (j % k); };
  for (std::uint32_t i = 0; i < n; ++i)
    for (std::uint32_t j = 0; j < k; ++j) {
      m.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      m.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  m.source = "torus";
  return m;
}

}  // namespace ae::test
