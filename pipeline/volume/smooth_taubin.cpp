// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/volume/smooth_taubin.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <utility>
#include <vector>

namespace ae::volume {

namespace {

// Compressed adjacency: neighbours of v are nbr[start[v] .. start[v + 1]), each once.
struct Adjacency {
  std::vector<std::uint32_t> start;
  std::vector<std::uint32_t> nbr;
};

Adjacency adjacency(const mesh::TriMesh& m) {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> edges;
  edges.reserve(m.triangles.size() * 6);
  for (const mesh::Triangle& t : m.triangles)
    for (std::size_t e = 0; e < 3; ++e) {
      edges.emplace_back(t[e], t[(e + 1) % 3]);
      edges.emplace_back(t[(e + 1) % 3], t[e]);
    }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  Adjacency a;
  a.start.assign(m.positions.size() + 1, 0);
  for (const auto& e : edges) ++a.start[e.first + 1];
  for (std::size_t v = 0; v < m.positions.size(); ++v) a.start[v + 1] += a.start[v];
  a.nbr.reserve(edges.size());
  for (const auto& e : edges) a.nbr.push_back(e.second);
  return a;
}

void step(std::vector<mesh::Vec3f>& p, std::vector<mesh::Vec3f>& scratch, const Adjacency& a, float factor) {
  scratch = p;
  for (std::size_t v = 0; v < p.size(); ++v) {
    const std::uint32_t b = a.start[v];
    const std::uint32_t e = a.start[v + 1];
    if (b == e) continue;
    std::array<double, 3> mean{0.0, 0.0, 0.0};
    for (std::uint32_t n = b; n < e; ++n)
      for (std::size_t c = 0; c < 3; ++c) mean[c] += static_cast<double>(p[a.nbr[n]][c]);
    for (std::size_t c = 0; c < 3; ++c) {
      const double centre = mean[c] / static_cast<double>(e - b);
      scratch[v][c] = static_cast<float>(static_cast<double>(p[v][c]) + factor * (centre - static_cast<double>(p[v][c])));
    }
  }
  std::swap(p, scratch);
}

}  // namespace

mesh::TriMesh smooth_taubin(mesh::TriMesh mesh, const TaubinOptions& options) {
  if (mesh.triangles.empty() || options.iterations <= 0) return mesh;
  const Adjacency a = adjacency(mesh);
  std::vector<mesh::Vec3f> scratch;
  for (int it = 0; it < options.iterations; ++it) {
    step(mesh.positions, scratch, a, options.lambda);
    step(mesh.positions, scratch, a, options.mu);
  }
  return mesh;
}

}  // namespace ae::volume
