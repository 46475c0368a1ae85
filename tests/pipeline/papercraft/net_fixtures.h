// SPDX-License-Identifier: GPL-2.0-or-later
// Hand-made nets for the packing and writer tests, independent of the real unfolder: small closed
// meshes (a tetrahedron, a cube) and a breadth-first unfolding along the edges a test chooses, with
// trapezoid tabs on every cut edge. No overlap checks: the tests pick meshes where none happens or
// where it does not matter.
#pragma once

#include <array>
#include <cmath>
#include <functional>
#include <map>
#include <queue>
#include <utility>
#include <vector>

#include "pipeline/mesh/tri_mesh.h"
#include "pipeline/papercraft/net.h"

namespace ae::test {

using papercraft::Vec2d;

/// A tetrahedron with four different edge lengths (so no two sides are confused by length),
/// counter-clockwise seen from outside, about `size` mm across.
inline mesh::TriMesh tetrahedron(float size = 60) {
  mesh::TriMesh m;
  m.positions = {{0, 0, 0}, {size, 0, 0}, {0.4f * size, 0.9f * size, 0}, {0.3f * size, 0.35f * size, 0.8f * size}};
  m.triangles = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {2, 0, 3}};
  m.source = "tetrahedron";
  return m;
}

/// An axis-aligned cube of side `size` mm, two triangles per side (their diagonals are flat folds).
inline mesh::TriMesh cube(float size = 40) {
  mesh::TriMesh m;
  for (int i = 0; i < 8; ++i)
    m.positions.push_back({(i & 1) ? size : 0.0f, (i & 2) ? size : 0.0f, (i & 4) ? size : 0.0f});
  m.triangles = {{0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6}, {0, 1, 5}, {0, 5, 4},
                 {2, 6, 7}, {2, 7, 3}, {0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}};
  m.source = "cube";
  return m;
}

namespace detail {
inline std::array<double, 3> sub(const mesh::Vec3f& a, const mesh::Vec3f& b) {
  return {double(a[0]) - b[0], double(a[1]) - b[1], double(a[2]) - b[2]};
}
inline std::array<double, 3> cross3(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
inline double dot3(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
inline double len3(const std::array<double, 3>& a) { return std::sqrt(dot3(a, a)); }
inline double shoelace(const std::array<Vec2d, 3>& c) {
  double s = 0;
  for (int k = 0; k < 3; ++k) s += c[k][0] * c[(k + 1) % 3][1] - c[(k + 1) % 3][0] * c[k][1];
  return s;
}
}  // namespace detail

/// Which 3D edges (vertex pair, smaller first) the unfolding may join.
using JoinRule = std::function<bool(std::uint32_t a, std::uint32_t b)>;
inline bool join_none(std::uint32_t, std::uint32_t) { return false; }
inline bool join_all(std::uint32_t, std::uint32_t) { return true; }

/// Breadth-first from the lowest unplaced face, joining across each allowed edge to an unplaced
/// face; every other edge is cut, labelled 1, 2, ... in edge order, with a trapezoid tab (45°
/// sides, `tab_mm` high, a triangle on short edges) on its first face's side. Pieces are numbered
/// in the order they are started; corners are piece-local, pages 0.
inline papercraft::Net unfold_along(const mesh::TriMesh& m, const JoinRule& join, double tab_mm = 5,
                                    papercraft::Sheet sheet = {}) {
  using namespace papercraft;
  Net net;
  net.sheet = sheet;
  const std::size_t nf = m.triangles.size();
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> edge_of;
  std::vector<std::array<std::uint32_t, 3>> face_edges(nf);
  for (std::uint32_t f = 0; f < nf; ++f) {
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = m.triangles[f][k], b = m.triangles[f][(k + 1) % 3];
      const auto key = std::minmax(a, b);
      auto [it, added] = edge_of.emplace(key, static_cast<std::uint32_t>(net.edges.size()));
      if (added) {
        NetEdge e;
        e.vertices = {key.first, key.second};
        e.faces = {f, f};
        net.edges.push_back(e);
      } else {
        net.edges[it->second].faces[1] = f;
      }
      face_edges[f][k] = it->second;
    }
  }
  const auto normal = [&](std::uint32_t f) {
    const auto& t = m.triangles[f];
    auto n = detail::cross3(detail::sub(m.positions[t[1]], m.positions[t[0]]),
                            detail::sub(m.positions[t[2]], m.positions[t[0]]));
    const double l = detail::len3(n);
    return std::array<double, 3>{n[0] / l, n[1] / l, n[2] / l};
  };
  const auto centre = [&](std::uint32_t f) {
    std::array<double, 3> c{0, 0, 0};
    for (const std::uint32_t v : m.triangles[f])
      for (int i = 0; i < 3; ++i) c[i] += m.positions[v][i] / 3.0;
    return c;
  };
  for (NetEdge& e : net.edges) {
    const auto nf0 = normal(e.faces[0]), nf1 = normal(e.faces[1]);
    const double angle = std::acos(std::clamp(detail::dot3(nf0, nf1), -1.0, 1.0)) * 180 / 3.14159265358979323846;
    const auto c0 = centre(e.faces[0]), c1 = centre(e.faces[1]);
    const std::array<double, 3> d{c1[0] - c0[0], c1[1] - c0[1], c1[2] - c0[2]};
    e.dihedral_deg = detail::dot3(d, nf0) <= 0 ? angle : -angle;
  }
  const auto dist3 = [&](std::uint32_t a, std::uint32_t b) {
    return detail::len3(detail::sub(m.positions[a], m.positions[b]));
  };

  net.corners.assign(nf, {});
  net.face_piece.assign(nf, -1);
  std::vector<bool> joined(net.edges.size(), false);
  for (std::uint32_t root = 0; root < nf; ++root) {
    if (net.face_piece[root] >= 0) continue;
    const int piece = static_cast<int>(net.pieces.size());
    net.pieces.push_back({piece + 1, {}, 0});
    const auto& t = m.triangles[root];
    const double l01 = dist3(t[0], t[1]), l02 = dist3(t[0], t[2]), l12 = dist3(t[1], t[2]);
    const double along = (l02 * l02 - l12 * l12 + l01 * l01) / (2 * l01);
    net.corners[root] = {Vec2d{0, 0}, Vec2d{l01, 0},
                         Vec2d{along, -std::sqrt(std::max(0.0, l02 * l02 - along * along))}};
    net.face_piece[root] = piece;
    std::queue<std::uint32_t> queue;
    queue.push(root);
    while (!queue.empty()) {
      const std::uint32_t f = queue.front();
      queue.pop();
      net.pieces[piece].faces.push_back(f);
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t e = face_edges[f][k];
        const NetEdge& edge = net.edges[e];
        const std::uint32_t g = edge.faces[0] == f ? edge.faces[1] : edge.faces[0];
        if (net.face_piece[g] >= 0 || !join(edge.vertices[0], edge.vertices[1])) continue;
        // Place g on the far side of the shared edge, corners in its triangle order.
        const std::uint32_t u = m.triangles[f][k], w = m.triangles[f][(k + 1) % 3];
        const Vec2d pu = net.corners[f][k], pw = net.corners[f][(k + 1) % 3];
        std::uint32_t x = 0;
        for (const std::uint32_t v : m.triangles[g])
          if (v != u && v != w) x = v;
        const double L = dist3(u, w), du = dist3(u, x), dw = dist3(w, x);
        const double a = (du * du - dw * dw + L * L) / (2 * L), h = std::sqrt(std::max(0.0, du * du - a * a));
        const Vec2d dir{(pw[0] - pu[0]) / L, (pw[1] - pu[1]) / L};
        std::array<Vec2d, 3> best{};
        for (const double side : {1.0, -1.0}) {
          const Vec2d px{pu[0] + a * dir[0] - side * h * dir[1], pu[1] + a * dir[1] + side * h * dir[0]};
          std::array<Vec2d, 3> c{};
          for (int j = 0; j < 3; ++j) {
            const std::uint32_t v = m.triangles[g][j];
            c[j] = v == u ? pu : v == w ? pw : px;
          }
          if (detail::shoelace(c) < 0) best = c;
        }
        net.corners[g] = best;
        net.face_piece[g] = piece;
        joined[e] = true;
        queue.push(g);
      }
    }
  }
  int label = 0;
  for (std::uint32_t e = 0; e < net.edges.size(); ++e) {
    NetEdge& edge = net.edges[e];
    if (joined[e]) {
      edge.kind = std::abs(edge.dihedral_deg) < 0.5 ? EdgeKind::flat
                  : edge.dihedral_deg > 0           ? EdgeKind::mountain
                                                    : EdgeKind::valley;
      continue;
    }
    edge.kind = EdgeKind::cut;
    edge.label = ++label;
    const std::uint32_t f = edge.faces[0];
    int k = 0;
    while (face_edges[f][k] != e) ++k;
    const Vec2d a = net.corners[f][k], b = net.corners[f][(k + 1) % 3], c = net.corners[f][(k + 2) % 3];
    const double L = std::hypot(b[0] - a[0], b[1] - a[1]);
    const Vec2d dir{(b[0] - a[0]) / L, (b[1] - a[1]) / L};
    Vec2d out{-dir[1], dir[0]};
    if ((c[0] - a[0]) * out[0] + (c[1] - a[1]) * out[1] > 0) out = {-out[0], -out[1]};
    Tab tab;
    tab.edge = e;
    tab.face = f;
    if (L > 2 * tab_mm + 1e-9) {
      tab.polygon = {a,
                     b,
                     {b[0] - tab_mm * dir[0] + tab_mm * out[0], b[1] - tab_mm * dir[1] + tab_mm * out[1]},
                     {a[0] + tab_mm * dir[0] + tab_mm * out[0], a[1] + tab_mm * dir[1] + tab_mm * out[1]}};
    } else {
      const double hh = L / 2;
      tab.polygon = {a, b, {(a[0] + b[0]) / 2 + hh * out[0], (a[1] + b[1]) / 2 + hh * out[1]}};
    }
    net.tabs.push_back(tab);
  }
  net.face_vertices.assign(m.triangles.begin(), m.triangles.end());
  return net;
}

}  // namespace ae::test
