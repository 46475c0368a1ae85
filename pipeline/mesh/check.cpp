// SPDX-License-Identifier: GPL-2.0-or-later
// Edges are found by sorting the 3·#F directed half-edges by their unordered key, which is
// faster and lighter than a hash map at atlas sizes.
#include "pipeline/mesh/check.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <vector>

#include "pipeline/mesh/remove_degenerate.h"

namespace ae::mesh {
namespace {

std::uint32_t find_root(std::vector<std::uint32_t>& parent, std::uint32_t v) {
  while (parent[v] != v) {
    parent[v] = parent[parent[v]];
    v = parent[v];
  }
  return v;
}

}  // namespace

std::vector<std::uint32_t> piece_labels(const TriMesh& mesh) {
  std::vector<std::uint32_t> parent(mesh.positions.size());
  std::iota(parent.begin(), parent.end(), 0u);
  for (const Triangle& t : mesh.triangles)
    for (std::size_t i = 1; i < 3; ++i) {
      const std::uint32_t ra = find_root(parent, t[0]), rb = find_root(parent, t[i]);
      if (ra != rb) parent[rb] = ra;
    }
  for (std::uint32_t v = 0; v < parent.size(); ++v) parent[v] = find_root(parent, v);
  return parent;
}

MeshReport check(const TriMesh& mesh) {
  MeshReport r;
  r.triangles = mesh.triangles.size();

  // Half-edge keys: unordered pair in the high bits order, direction in bit 0 of a side array.
  struct HalfEdge {
    std::uint64_t key;  // (min << 32) | max
    bool forward;       // traversed min -> max
  };
  std::vector<HalfEdge> edges;
  edges.reserve(mesh.triangles.size() * 3);
  std::vector<bool> used(mesh.positions.size(), false);

  for (const Triangle& t : mesh.triangles) {
    if (is_degenerate(mesh, t)) ++r.degenerate_triangles;
    for (int i = 0; i < 3; ++i) {
      const std::uint32_t a = t[static_cast<std::size_t>(i)];
      const std::uint32_t b = t[static_cast<std::size_t>((i + 1) % 3)];
      used[a] = true;
      if (a == b) continue;
      const std::uint32_t lo = std::min(a, b), hi = std::max(a, b);
      edges.push_back({(std::uint64_t{lo} << 32) | hi, a < b});
    }
    // Area and signed volume (tetrahedra to the origin), in double.
    const Vec3f& p0 = mesh.positions[t[0]];
    const Vec3f& p1 = mesh.positions[t[1]];
    const Vec3f& p2 = mesh.positions[t[2]];
    const double ax = double{p1[0]} - p0[0], ay = double{p1[1]} - p0[1], az = double{p1[2]} - p0[2];
    const double bx = double{p2[0]} - p0[0], by = double{p2[1]} - p0[1], bz = double{p2[2]} - p0[2];
    const double cx = ay * bz - az * by, cy = az * bx - ax * bz, cz = ax * by - ay * bx;
    r.area_mm2 += 0.5 * std::sqrt(cx * cx + cy * cy + cz * cz);
    r.volume_mm3 += (double{p0[0]} * (double{p1[1]} * p2[2] - double{p1[2]} * p2[1]) +
                     double{p0[1]} * (double{p1[2]} * p2[0] - double{p1[0]} * p2[2]) +
                     double{p0[2]} * (double{p1[0]} * p2[1] - double{p1[1]} * p2[0])) / 6.0;
  }

  std::sort(edges.begin(), edges.end(), [](const HalfEdge& x, const HalfEdge& y) { return x.key < y.key; });
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i;
    std::size_t fwd = 0;
    while (j < edges.size() && edges[j].key == edges[i].key) {
      fwd += edges[j].forward ? 1 : 0;
      ++j;
    }
    const std::size_t n = j - i;
    if (n == 1) ++r.boundary_edges;
    else if (n > 2) ++r.nonmanifold_edges;
    else if (fwd != 1) ++r.inconsistent_edges;
    i = j;
  }

  const std::vector<std::uint32_t> piece = piece_labels(mesh);
  for (std::uint32_t v = 0; v < used.size(); ++v) {
    if (!used[v]) continue;
    ++r.vertices;
    if (piece[v] == v) ++r.components;
  }
  r.closed = r.triangles > 0 && r.boundary_edges == 0;
  r.manifold = r.nonmanifold_edges == 0;
  r.oriented = r.triangles > 0 && r.inconsistent_edges == 0 && (!r.closed || r.volume_mm3 > 0.0);
  return r;
}

std::string describe(const MeshReport& r) {
  std::string s = fmt::format("{} vertices, {} triangles, ", r.vertices, r.triangles);
  s += r.closed ? "closed" : fmt::format("open ({} boundary edges)", r.boundary_edges);
  s += r.manifold ? ", manifold" : fmt::format(", non-manifold ({} edges)", r.nonmanifold_edges);
  if (r.oriented) s += ", oriented";
  else if (r.inconsistent_edges > 0) s += fmt::format(", inconsistent winding ({} edges)", r.inconsistent_edges);
  else s += ", inward-facing";
  if (r.degenerate_triangles > 0) s += fmt::format(", {} degenerate triangles", r.degenerate_triangles);
  s += fmt::format(", {} component{}, area {:.1f} mm², volume {:.1f} mm³", r.components, r.components == 1 ? "" : "s",
                   r.area_mm2, r.volume_mm3);
  return s;
}

}  // namespace ae::mesh
