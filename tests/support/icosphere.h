// SPDX-License-Identifier: GPL-2.0-or-later
// Analytic test geometry shared by the mesh and renderer tests: an icosphere whose vertices lie
// exactly on the sphere (computed in double, then stored as the mesh's floats).
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <utility>
#include <vector>

#include "pipeline/mesh/tri_mesh.h"

namespace ae::test {

/// An icosphere: the icosahedron subdivided `level` times, vertices projected onto the sphere,
/// faces counter-clockwise seen from outside. 20·4^level triangles.
inline ae::mesh::TriMesh icosphere(int level, double radius = 10.0, std::array<double, 3> centre = {0, 0, 0}) {
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<std::array<double, 3>> p = {{-1, t, 0},  {1, t, 0},  {-1, -t, 0}, {1, -t, 0}, {0, -1, t},  {0, 1, t},
                                          {0, -1, -t}, {0, 1, -t}, {t, 0, -1},  {t, 0, 1},  {-t, 0, -1}, {-t, 0, 1}};
  std::vector<ae::mesh::Triangle> f = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                       {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                       {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                       {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  auto unit = [](std::array<double, 3> v) {
    const double l = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    return std::array<double, 3>{v[0] / l, v[1] / l, v[2] / l};
  };
  for (auto& v : p) v = unit(v);
  for (int l = 0; l < level; ++l) {
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> mid;
    auto midpoint = [&](std::uint32_t a, std::uint32_t b) {
      const auto key = std::minmax(a, b);
      if (auto it = mid.find(key); it != mid.end()) return it->second;
      p.push_back(unit({p[a][0] + p[b][0], p[a][1] + p[b][1], p[a][2] + p[b][2]}));
      const auto idx = static_cast<std::uint32_t>(p.size() - 1);
      mid.emplace(key, idx);
      return idx;
    };
    std::vector<ae::mesh::Triangle> next;
    for (const auto& tri : f) {
      const std::uint32_t a = midpoint(tri[0], tri[1]), b = midpoint(tri[1], tri[2]), c = midpoint(tri[2], tri[0]);
      next.push_back({tri[0], a, c});
      next.push_back({tri[1], b, a});
      next.push_back({tri[2], c, b});
      next.push_back({a, b, c});
    }
    f.swap(next);
  }
  ae::mesh::TriMesh m;
  for (const auto& v : p)
    m.positions.push_back({static_cast<float>(centre[0] + radius * v[0]), static_cast<float>(centre[1] + radius * v[1]),
                           static_cast<float>(centre[2] + radius * v[2])});
  m.triangles = f;
  m.source = "icosphere";
  return m;
}

}  // namespace ae::test
