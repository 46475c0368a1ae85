// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/papercraft/topology.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

#include "pipeline/papercraft/overlap_2d.h"

namespace ae::papercraft {
namespace {

using V3 = std::array<double, 3>;

V3 pos(const mesh::TriMesh& m, std::uint32_t v) {
  const auto& p = m.positions[v];
  return {p[0], p[1], p[2]};
}
V3 sub(const V3& a, const V3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
V3 cross(const V3& a, const V3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double dot(const V3& a, const V3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
double norm(const V3& a) { return std::sqrt(dot(a, a)); }

std::uint32_t find_root(std::vector<std::uint32_t>& parent, std::uint32_t x) {
  while (parent[x] != x) x = parent[x] = parent[parent[x]];
  return x;
}

std::string plural(std::size_t n, const char* one, const char* many) {
  return fmt::format("{} {}", n, n == 1 ? one : many);
}

/// Indices in range, finite positions, no zero-length edge or zero-area face.
Status check_faces(const mesh::TriMesh& m) {
  if (m.triangles.empty()) return fail(ErrorKind::invalid_input, "the mesh has no faces");
  for (std::size_t f = 0; f < m.triangles.size(); ++f)
    for (std::uint32_t v : m.triangles[f])
      if (v >= m.positions.size())
        return fail(ErrorKind::invalid_input,
                    fmt::format("face {} uses vertex {}, the mesh has {} vertices", f, v, m.positions.size()));
  for (std::size_t v = 0; v < m.positions.size(); ++v)
    for (float c : m.positions[v])
      if (!std::isfinite(c)) return fail(ErrorKind::invalid_input, fmt::format("vertex {} is not finite", v));
  std::size_t degenerate = 0, example = 0;
  for (std::size_t f = 0; f < m.triangles.size(); ++f) {
    const auto& t = m.triangles[f];
    const V3 a = pos(m, t[0]), b = pos(m, t[1]), c = pos(m, t[2]);
    const double longest = std::max({norm(sub(b, a)), norm(sub(c, b)), norm(sub(a, c))});
    const double twice_area = norm(cross(sub(b, a), sub(c, a)));
    // Zero-length edge, or a sliver whose height is a billionth of its length: no paper triangle.
    const bool bad =
        t[0] == t[1] || t[1] == t[2] || t[2] == t[0] || longest <= 0 || twice_area <= 1e-9 * longest * longest;
    if (bad && degenerate++ == 0) example = f;
  }
  if (degenerate > 0)
    return fail(ErrorKind::invalid_input,
                fmt::format("{} (zero area or a zero-length edge), e.g. face {}",
                            plural(degenerate, "degenerate face", "degenerate faces"), example));
  return ok();
}

struct HalfEdge {
  std::uint64_t key;  // smaller vertex << 32 | larger
  std::uint32_t face;
  std::uint8_t side;
};

/// Faces around each vertex form one fan (the mesh is already closed and edge-manifold).
Status check_vertex_fans(const mesh::TriMesh& m, const MeshTopology& topo) {
  const std::size_t faces = m.triangles.size();
  std::vector<std::uint8_t> seen(3 * faces, 0);
  std::vector<std::uint32_t> fans(m.positions.size(), 0);
  std::size_t bad = 0;
  std::uint32_t example = 0;
  for (std::size_t start = 0; start < 3 * faces; ++start) {
    if (seen[start]) continue;
    const std::uint32_t v = m.triangles[start / 3][start % 3];
    if (++fans[v] == 2 && bad++ == 0) example = v;
    std::size_t corner = start;
    while (!seen[corner]) {
      seen[corner] = 1;
      // The edge arriving at this corner, side (c + 2) % 3, leads to the next face around v.
      const std::uint32_t f = static_cast<std::uint32_t>(corner / 3);
      const std::uint32_t e = topo.face_edges[f][(corner % 3 + 2) % 3];
      const NetEdge& edge = topo.edges[e];
      const std::uint32_t g = edge.faces[0] == f ? edge.faces[1] : edge.faces[0];
      const auto& tg = m.triangles[g];
      const std::size_t c = static_cast<std::size_t>(std::find(tg.begin(), tg.end(), v) - tg.begin());
      corner = 3 * static_cast<std::size_t>(g) + c;
    }
  }
  if (bad > 0)
    return fail(ErrorKind::invalid_input,
                fmt::format("{} (faces touching only at the vertex), e.g. vertex {}",
                            plural(bad, "non-manifold vertex", "non-manifold vertices"), example));
  return ok();
}

/// Euler characteristic V - E + F = 2 per connected piece; signed volume > 0 (normals outwards).
Status check_genus_and_volume(const mesh::TriMesh& m, const MeshTopology& topo) {
  const auto faces = static_cast<std::uint32_t>(m.triangles.size());
  std::vector<std::uint32_t> parent(faces);
  std::iota(parent.begin(), parent.end(), 0U);
  for (const NetEdge& e : topo.edges) parent[find_root(parent, e.faces[0])] = find_root(parent, e.faces[1]);
  std::size_t components = 0;
  for (std::uint32_t f = 0; f < faces; ++f) components += find_root(parent, f) == f;
  std::vector<std::uint8_t> used(m.positions.size(), 0);
  for (const auto& t : m.triangles)
    for (std::uint32_t v : t) used[v] = 1;
  const auto vertices = static_cast<long long>(std::count(used.begin(), used.end(), 1));
  const long long euler = vertices - static_cast<long long>(topo.edges.size()) + faces;
  const long long expected = 2 * static_cast<long long>(components);
  if (euler != expected)
    return fail(ErrorKind::invalid_input,
                fmt::format("genus {} (Euler characteristic {}{}); only genus 0 (sphere-like) meshes unfold",
                            (expected - euler) / 2, euler,
                            components > 1 ? fmt::format(" over {} pieces", components) : std::string{}));
  double volume6 = 0;
  for (const auto& t : m.triangles) volume6 += dot(pos(m, t[0]), cross(pos(m, t[1]), pos(m, t[2])));
  if (!(volume6 > 0))
    return fail(
        ErrorKind::invalid_input,
        fmt::format("the faces are oriented inwards (signed volume {:.6g} mm^3); flip the triangles", volume6 / 6));
  return ok();
}

/// Edges from the triangles: open, non-manifold and inconsistently oriented edges are errors.
Result<MeshTopology> collect_edges(const mesh::TriMesh& m) {
  std::vector<HalfEdge> half;
  half.reserve(3 * m.triangles.size());
  for (std::size_t f = 0; f < m.triangles.size(); ++f)
    for (std::uint8_t s = 0; s < 3; ++s) {
      const std::uint32_t a = m.triangles[f][s], b = m.triangles[f][(s + 1) % 3];
      half.push_back(
          {(static_cast<std::uint64_t>(std::min(a, b)) << 32) | std::max(a, b), static_cast<std::uint32_t>(f), s});
    }
  std::sort(half.begin(), half.end(),
            [](const HalfEdge& x, const HalfEdge& y) { return x.key != y.key ? x.key < y.key : x.face < y.face; });
  MeshTopology topo;
  topo.face_edges.resize(m.triangles.size());
  std::size_t open = 0, nonmanifold = 0, flipped = 0;
  std::uint64_t open_ex = 0, nonmanifold_ex = 0, flipped_ex = 0;
  for (std::size_t i = 0; i < half.size();) {
    std::size_t j = i;
    while (j < half.size() && half[j].key == half[i].key) ++j;
    const std::uint64_t key = half[i].key;
    if (j - i == 1) {
      if (open++ == 0) open_ex = key;
    } else if (j - i > 2) {
      if (nonmanifold++ == 0) nonmanifold_ex = key;
    } else {
      const HalfEdge& h0 = half[i];
      const HalfEdge& h1 = half[i + 1];
      if (m.triangles[h0.face][h0.side] == m.triangles[h1.face][h1.side] && flipped++ == 0) flipped_ex = key;
      NetEdge e;
      e.vertices = {static_cast<std::uint32_t>(key >> 32), static_cast<std::uint32_t>(key & 0xffffffffU)};
      e.faces = {h0.face, h1.face};
      const auto index = static_cast<std::uint32_t>(topo.edges.size());
      topo.face_edges[h0.face][h0.side] = index;
      topo.face_edges[h1.face][h1.side] = index;
      topo.edges.push_back(e);
      topo.edge_sides.push_back({h0.side, h1.side});
    }
    i = j;
  }
  auto between = [](std::uint64_t key) {
    return fmt::format("between vertices {} and {}", key >> 32, key & 0xffffffffU);
  };
  if (open > 0)
    return fail(ErrorKind::invalid_input, fmt::format("the mesh is not closed: {} (one face only), e.g. {}",
                                                      plural(open, "open edge", "open edges"), between(open_ex)));
  if (nonmanifold > 0)
    return fail(ErrorKind::invalid_input,
                fmt::format("{} (three or more faces), e.g. {}",
                            plural(nonmanifold, "non-manifold edge", "non-manifold edges"), between(nonmanifold_ex)));
  if (flipped > 0)
    return fail(ErrorKind::invalid_input,
                fmt::format("the faces are not consistently oriented: {} run the same way in both faces, e.g. {}",
                            plural(flipped, "edge", "edges"), between(flipped_ex)));
  return topo;
}

V3 unit_normal(const mesh::TriMesh& m, std::uint32_t f) {
  const auto& t = m.triangles[f];
  const V3 n = cross(sub(pos(m, t[1]), pos(m, t[0])), sub(pos(m, t[2]), pos(m, t[0])));
  const double l = norm(n);
  return {n[0] / l, n[1] / l, n[2] / l};
}

}  // namespace

double signed_dihedral_deg(const std::array<double, 3>& n0, const std::array<double, 3>& n1,
                           const std::array<double, 3>& a, const std::array<double, 3>& b) {
  const V3 d = sub(b, a);
  const double l = norm(d);
  const V3 u{d[0] / l, d[1] / l, d[2] / l};
  return std::atan2(dot(cross(n0, n1), u), dot(n0, n1)) * 180.0 / 3.14159265358979323846;
}

Result<MeshTopology> build_topology(const mesh::TriMesh& paper, double flat_fold_deg) {
  AE_TRY(check_faces(paper), "the paper mesh cannot be unfolded");
  auto topo = collect_edges(paper);
  if (!topo) return std::move(topo).context("the paper mesh cannot be unfolded");
  AE_TRY(check_vertex_fans(paper, *topo), "the paper mesh cannot be unfolded");
  AE_TRY(check_genus_and_volume(paper, *topo), "the paper mesh cannot be unfolded");
  for (std::size_t i = 0; i < topo->edges.size(); ++i) {
    NetEdge& e = topo->edges[i];
    // Face 0 runs a -> b around its outside; that direction gives the angle its sign.
    const auto& t0 = paper.triangles[e.faces[0]];
    const std::uint8_t s0 = topo->edge_sides[i][0];
    const std::uint32_t a = t0[s0], b = t0[(s0 + 1) % 3];
    e.dihedral_deg = signed_dihedral_deg(unit_normal(paper, e.faces[0]), unit_normal(paper, e.faces[1]), pos(paper, a),
                                         pos(paper, b));
    e.kind = std::abs(e.dihedral_deg) < flat_fold_deg ? EdgeKind::flat
             : e.dihedral_deg > 0                     ? EdgeKind::mountain
                                                      : EdgeKind::valley;
  }
  return topo;
}

Status check_unfoldable(const mesh::TriMesh& paper) {
  auto topo = build_topology(paper, 0.5);
  if (!topo) return topo.error();
  return ok();
}

Status check_faces_fit(const mesh::TriMesh& paper, const Sheet& sheet) {
  const double w = sheet.width_mm - 2 * sheet.margin_mm, h = sheet.height_mm - 2 * sheet.margin_mm;
  for (std::size_t f = 0; f < paper.triangles.size(); ++f) {
    const auto& t = paper.triangles[f];
    const V3 a = pos(paper, t[0]), b = pos(paper, t[1]), c = pos(paper, t[2]);
    const double ab = norm(sub(b, a)), ac = norm(sub(c, a)), bc = norm(sub(c, b));
    const double x = (ab * ab + ac * ac - bc * bc) / (2 * ab);
    const double y = std::sqrt(std::max(0.0, ac * ac - x * x));
    if (!fits_rectangle(convex_hull({Vec2d{0, 0}, Vec2d{ab, 0}, Vec2d{x, y}}), w, h))
      return fail(
          ErrorKind::invalid_input,
          fmt::format("face {} is {:.1f} mm across, the printable area of {} with {:g} mm margins is {:g} x {:g} mm", f,
                      std::max({ab, ac, bc}), sheet.name, sheet.margin_mm, w, h));
  }
  return ok();
}

}  // namespace ae::papercraft
