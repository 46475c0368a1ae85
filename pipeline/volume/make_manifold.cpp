// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/volume/make_manifold.h"

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

namespace ae::volume {

namespace {

std::uint64_t key(std::uint32_t a, std::uint32_t b) { return (static_cast<std::uint64_t>(a) << 32) | b; }

std::uint32_t find(std::vector<std::uint32_t>& parent, std::uint32_t x) {
  while (parent[x] != x) {
    parent[x] = parent[parent[x]];
    x = parent[x];
  }
  return x;
}

}  // namespace

mesh::TriMesh make_manifold(const mesh::TriMesh& in, ManifoldFixReport* report) {
  ManifoldFixReport rep;
  mesh::TriMesh out;
  out.source = in.source;
  out.positions = in.positions;

  // 1. Directed edges used at most once, undirected edges by at most two triangles.
  std::unordered_set<std::uint64_t> directed;
  std::unordered_map<std::uint64_t, int> undirected;
  directed.reserve(in.triangles.size() * 3);
  undirected.reserve(in.triangles.size() * 3);
  const auto fits = [&directed, &undirected](const mesh::Triangle& t) {
    for (std::size_t e = 0; e < 3; ++e) {
      const std::uint32_t a = t[e];
      const std::uint32_t b = t[(e + 1) % 3];
      if (directed.count(key(a, b)) != 0) return false;
      const auto it = undirected.find(key(std::min(a, b), std::max(a, b)));
      if (it != undirected.end() && it->second >= 2) return false;
    }
    return true;
  };
  for (mesh::Triangle t : in.triangles) {
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) {
      ++rep.dropped;
      continue;
    }
    if (!fits(t)) {
      std::swap(t[1], t[2]);
      if (!fits(t)) {
        ++rep.dropped;
        continue;
      }
      ++rep.flipped;
    }
    for (std::size_t e = 0; e < 3; ++e) {
      const std::uint32_t a = t[e];
      const std::uint32_t b = t[(e + 1) % 3];
      directed.insert(key(a, b));
      ++undirected[key(std::min(a, b), std::max(a, b))];
    }
    out.triangles.push_back(t);
  }

  // 2. Fans: corners (triangle, slot) around one vertex joined through shared edges.
  const std::size_t corners = out.triangles.size() * 3;
  std::vector<std::uint32_t> parent(corners);
  std::iota(parent.begin(), parent.end(), 0U);
  std::unordered_map<std::uint64_t, std::uint32_t> edge_corner;  // (v, w) -> a corner at v on edge v-w
  edge_corner.reserve(corners * 2);
  for (std::size_t f = 0; f < out.triangles.size(); ++f)
    for (std::size_t s = 0; s < 3; ++s) {
      const auto& t = out.triangles[f];
      const std::uint32_t v = t[s];
      const auto corner = static_cast<std::uint32_t>(3 * f + s);
      for (const std::uint32_t w : {t[(s + 1) % 3], t[(s + 2) % 3]}) {
        const auto [it, inserted] = edge_corner.emplace(key(v, w), corner);
        if (!inserted) parent[find(parent, corner)] = find(parent, it->second);
      }
    }
  std::unordered_map<std::uint32_t, std::uint32_t> fan_vertex;  // fan root corner -> vertex
  std::vector<std::uint8_t> vertex_taken(out.positions.size(), 0);
  for (std::size_t f = 0; f < out.triangles.size(); ++f)
    for (std::size_t s = 0; s < 3; ++s) {
      const std::uint32_t root = find(parent, static_cast<std::uint32_t>(3 * f + s));
      const std::uint32_t v = out.triangles[f][s];
      auto it = fan_vertex.find(root);
      if (it == fan_vertex.end()) {
        std::uint32_t nv = v;
        if (vertex_taken[v] != 0) {
          nv = static_cast<std::uint32_t>(out.positions.size());
          out.positions.push_back(out.positions[v]);
          ++rep.split_vertices;
        }
        vertex_taken[v] = 1;
        it = fan_vertex.emplace(root, nv).first;
      }
      out.triangles[f][s] = it->second;
    }
  if (report != nullptr) *report = rep;
  return out;
}

}  // namespace ae::volume
