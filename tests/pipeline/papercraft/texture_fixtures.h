// SPDX-License-Identifier: GPL-2.0-or-later
// Small hand-made inputs for the texture tests: a box paper mesh, UV spheres as structures, and a
// packed net in which every face is its own piece (laid out in a grid), so no unfolder is needed.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <utility>
#include <vector>

#include "pipeline/mesh/tri_mesh.h"
#include "pipeline/papercraft/net.h"

namespace ae::papercraft::testing {

using Vec3d = std::array<double, 3>;

/// Turn every triangle counter-clockwise seen from outside, for a mesh star-shaped around `centre`.
inline void orient_outward(mesh::TriMesh& m, const Vec3d& centre) {
  for (mesh::Triangle& t : m.triangles) {
    const auto& a = m.positions[t[0]];
    const auto& b = m.positions[t[1]];
    const auto& c = m.positions[t[2]];
    const double e1[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, e2[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    const double n[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]};
    const double out[3] = {(a[0] + b[0] + c[0]) / 3 - centre[0], (a[1] + b[1] + c[1]) / 3 - centre[1],
                           (a[2] + b[2] + c[2]) / 3 - centre[2]};
    if (n[0] * out[0] + n[1] * out[1] + n[2] * out[2] < 0) std::swap(t[1], t[2]);
  }
}

/// The cube [-h, h]³: 8 vertices, 12 triangles (two per side).
inline mesh::TriMesh box_mesh(double h) {
  mesh::TriMesh m;
  for (int i = 0; i < 8; ++i)
    m.positions.push_back({float(i & 1 ? h : -h), float(i & 2 ? h : -h), float(i & 4 ? h : -h)});
  // Each side as two triangles over its 4 corners (a, b, d, c in a cycle).
  const std::array<std::array<std::uint32_t, 4>, 6> sides{
      {{0, 1, 3, 2}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 3, 7, 6}, {0, 2, 6, 4}, {1, 3, 7, 5}}};
  for (const auto& s : sides) {
    m.triangles.push_back({s[0], s[1], s[2]});
    m.triangles.push_back({s[0], s[2], s[3]});
  }
  orient_outward(m, {0, 0, 0});
  return m;
}

/// A UV sphere (closed, outward).
inline mesh::TriMesh sphere_mesh(const Vec3d& centre, double r, int rings = 16, int segments = 32) {
  const double pi = std::acos(-1.0);
  mesh::TriMesh m;
  m.positions.push_back({float(centre[0]), float(centre[1]), float(centre[2] + r)});
  for (int i = 1; i < rings; ++i) {
    const double th = pi * i / rings;
    for (int j = 0; j < segments; ++j) {
      const double ph = 2 * pi * j / segments;
      m.positions.push_back({float(centre[0] + r * std::sin(th) * std::cos(ph)),
                             float(centre[1] + r * std::sin(th) * std::sin(ph)), float(centre[2] + r * std::cos(th))});
    }
  }
  const auto south = std::uint32_t(m.positions.size());
  m.positions.push_back({float(centre[0]), float(centre[1]), float(centre[2] - r)});
  auto ring = [&](int i, int j) { return std::uint32_t(1 + (i - 1) * segments + (j % segments)); };
  for (int j = 0; j < segments; ++j) {
    m.triangles.push_back({0, ring(1, j), ring(1, j + 1)});
    m.triangles.push_back({south, ring(rings - 1, j + 1), ring(rings - 1, j)});
    for (int i = 1; i + 1 < rings; ++i) {
      m.triangles.push_back({ring(i, j), ring(i + 1, j), ring(i + 1, j + 1)});
      m.triangles.push_back({ring(i, j), ring(i + 1, j + 1), ring(i, j + 1)});
    }
  }
  orient_outward(m, centre);
  return m;
}

/// Every face of `paper` its own piece, flattened isometrically (corners counter-clockwise to the
/// reader, y down) into a grid of `slot_mm` cells inside the margins; `per_page` faces per page.
/// Edges: every 3D edge once, as a cut (no tabs: the texture stage does not need them).
inline Net one_piece_per_face(const mesh::TriMesh& paper, double slot_mm, int per_page) {
  Net net;
  const int columns = int((net.sheet.width_mm - 2 * net.sheet.margin_mm) / slot_mm);
  for (std::uint32_t f = 0; f < paper.triangles.size(); ++f) {
    const auto& t = paper.triangles[f];
    Vec3d p[3];
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 3; ++k) p[i][std::size_t(k)] = paper.positions[t[std::size_t(i)]][std::size_t(k)];
    const Vec3d e1{p[1][0] - p[0][0], p[1][1] - p[0][1], p[1][2] - p[0][2]};
    const Vec3d e2{p[2][0] - p[0][0], p[2][1] - p[0][1], p[2][2] - p[0][2]};
    const double a = std::sqrt(e1[0] * e1[0] + e1[1] * e1[1] + e1[2] * e1[2]);
    const double x = (e1[0] * e2[0] + e1[1] * e2[1] + e1[2] * e2[2]) / a;
    const double h = std::sqrt(std::max(0.0, e2[0] * e2[0] + e2[1] * e2[1] + e2[2] * e2[2] - x * x));
    const int slot = int(f) % per_page, page = int(f) / per_page + 1;
    const double ox = net.sheet.margin_mm + (slot % columns) * slot_mm + 0.1 * slot_mm;
    const double oy = net.sheet.margin_mm + (slot / columns) * slot_mm + 0.9 * slot_mm;
    net.corners.push_back({Vec2d{ox, oy}, Vec2d{ox + a, oy}, Vec2d{ox + x, oy - h}});  // y down: CCW to the reader
    net.face_piece.push_back(int(f));
    net.pieces.push_back({int(f) + 1, {f}, page});
    net.pages = std::max(net.pages, page);
  }
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::vector<std::uint32_t>> faces_of;
  for (std::uint32_t f = 0; f < paper.triangles.size(); ++f)
    for (int i = 0; i < 3; ++i) {
      std::uint32_t a = paper.triangles[f][std::size_t(i)], b = paper.triangles[f][std::size_t((i + 1) % 3)];
      if (a > b) std::swap(a, b);
      faces_of[{a, b}].push_back(f);
    }
  int label = 0;
  for (const auto& [v, fs] : faces_of) {
    NetEdge e;
    e.vertices = {v.first, v.second};
    e.faces = {fs.at(0), fs.size() > 1 ? fs[1] : fs[0]};
    e.kind = EdgeKind::cut;
    e.label = ++label;
    net.edges.push_back(e);
  }
  return net;
}

}  // namespace ae::papercraft::testing
