// SPDX-License-Identifier: GPL-2.0-or-later
// An independent closedness/orientation count for the volume tests (kept apart from
// pipeline/mesh/check so that the two cannot share a bug).
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <utility>

#include "pipeline/mesh/tri_mesh.h"

namespace ae::volume::test {

struct Topology {
  std::size_t boundary_edges = 0;      // undirected edges with one triangle
  std::size_t nonmanifold_edges = 0;   // with three or more
  std::size_t misoriented_edges = 0;   // a directed edge used twice
  std::size_t nonmanifold_vertices = 0;  // vertex whose triangle fan is not one cycle
  std::size_t degenerate = 0;          // repeated index
  double volume_mm3 = 0.0;             // signed, divergence theorem
  [[nodiscard]] bool closed_manifold() const {
    return boundary_edges == 0 && nonmanifold_edges == 0 && misoriented_edges == 0 && nonmanifold_vertices == 0 &&
           degenerate == 0;
  }
};

inline Topology topology(const mesh::TriMesh& m) {
  Topology t;
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
  for (const auto& tri : m.triangles) {
    if (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2]) ++t.degenerate;
    for (int e = 0; e < 3; ++e) ++directed[{tri[static_cast<std::size_t>(e)], tri[static_cast<std::size_t>((e + 1) % 3)]}];
    const auto& a = m.positions[tri[0]];
    const auto& b = m.positions[tri[1]];
    const auto& c = m.positions[tri[2]];
    t.volume_mm3 += (static_cast<double>(a[0]) * (static_cast<double>(b[1]) * c[2] - static_cast<double>(b[2]) * c[1]) -
                     static_cast<double>(a[1]) * (static_cast<double>(b[0]) * c[2] - static_cast<double>(b[2]) * c[0]) +
                     static_cast<double>(a[2]) * (static_cast<double>(b[0]) * c[1] - static_cast<double>(b[1]) * c[0])) /
                    6.0;
  }
  for (const auto& [edge, n] : directed) {
    if (n > 1) ++t.misoriented_edges;
    if (edge.first > edge.second && directed.count({edge.second, edge.first}) != 0) continue;
    const int reverse = directed.count({edge.second, edge.first}) != 0 ? directed.at({edge.second, edge.first}) : 0;
    const int total = n + reverse;
    if (total == 1) ++t.boundary_edges;
    if (total > 2) ++t.nonmanifold_edges;
  }
  // Vertex links: in a closed oriented manifold, the "next" map around each vertex is one cycle.
  std::map<std::uint32_t, std::map<std::uint32_t, std::uint32_t>> link;
  for (const auto& tri : m.triangles)
    for (int e = 0; e < 3; ++e)
      link[tri[static_cast<std::size_t>(e)]][tri[static_cast<std::size_t>((e + 1) % 3)]] = tri[static_cast<std::size_t>((e + 2) % 3)];
  for (const auto& [v, next] : link) {
    std::uint32_t start = next.begin()->first;
    std::uint32_t at = start;
    std::size_t steps = 0;
    do {
      auto it = next.find(at);
      if (it == next.end()) break;
      at = it->second;
      ++steps;
    } while (at != start && steps <= next.size());
    if (steps != next.size() || at != start) ++t.nonmanifold_vertices;
  }
  return t;
}

}  // namespace ae::volume::test
