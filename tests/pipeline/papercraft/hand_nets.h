// SPDX-License-Identifier: GPL-2.0-or-later
// Hand-made nets for the checker's tests: a tetrahedron (one piece, the central face and its three
// neighbours) and a cube (one piece per square, on two pages), laid out face by face from the exact
// 3D edge lengths, with one trapezoid tab per cut edge and labels 1, 2, ...; and a tiny writer of
// the files `edutainer unfold` writes (paper.obj, net.obj, net-N.svg), written here on purpose
// apart from the real writers so that the reader is tested against the format, not the writer.
#pragma once

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <queue>
#include <set>
#include <string>
#include <vector>

#include "pipeline/mesh/tri_mesh.h"
#include "pipeline/papercraft/net.h"

namespace ae::test {

using papercraft::Net;
using papercraft::Vec2d;

inline mesh::TriMesh tetrahedron(double side = 60) {
  mesh::TriMesh m;
  const double h = side * std::sqrt(2.0 / 3.0), r = side / std::sqrt(3.0);
  m.positions = {{0, 0, static_cast<float>(h)},
                 {static_cast<float>(r), 0, 0},
                 {static_cast<float>(-r / 2), static_cast<float>(side / 2), 0},
                 {static_cast<float>(-r / 2), static_cast<float>(-side / 2), 0}};
  m.triangles = {{1, 2, 3}, {0, 2, 1}, {0, 3, 2}, {0, 1, 3}};  // CCW seen from outside
  m.source = "tetrahedron";
  return m;
}

inline mesh::TriMesh cube(float side = 40) {
  mesh::TriMesh m;
  for (int i = 0; i < 8; ++i) m.positions.push_back({(i & 1) * side, ((i >> 1) & 1) * side, ((i >> 2) & 1) * side});
  const auto v = [](int x, int y, int z) { return static_cast<std::uint32_t>(x + 2 * y + 4 * z); };
  const std::vector<std::array<std::uint32_t, 4>> quads = {
      {v(0, 0, 0), v(0, 1, 0), v(1, 1, 0), v(1, 0, 0)}, {v(0, 0, 1), v(1, 0, 1), v(1, 1, 1), v(0, 1, 1)},
      {v(0, 0, 0), v(1, 0, 0), v(1, 0, 1), v(0, 0, 1)}, {v(0, 1, 0), v(0, 1, 1), v(1, 1, 1), v(1, 1, 0)},
      {v(0, 0, 0), v(0, 0, 1), v(0, 1, 1), v(0, 1, 0)}, {v(1, 0, 0), v(1, 1, 0), v(1, 1, 1), v(1, 0, 1)}};
  for (const auto& q : quads) {
    m.triangles.push_back({q[0], q[1], q[2]});
    m.triangles.push_back({q[0], q[2], q[3]});
  }
  m.source = "cube";
  return m;
}

struct PiecePlan {
  std::vector<std::uint32_t> faces;  // connected; the first is laid first
  int page = 1;
  Vec2d at{};  // where the corner of the piece's faces' bounding box goes
};

inline std::pair<std::uint32_t, std::uint32_t> sorted(std::uint32_t a, std::uint32_t b) {
  return a < b ? std::pair{a, b} : std::pair{b, a};
}

inline double length3(const mesh::TriMesh& m, std::uint32_t a, std::uint32_t b) {
  const auto& p = m.positions[a];
  const auto& q = m.positions[b];
  return std::sqrt(double(p[0] - q[0]) * (p[0] - q[0]) + double(p[1] - q[1]) * (p[1] - q[1]) +
                   double(p[2] - q[2]) * (p[2] - q[2]));
}

// The third corner of a triangle standing on A->B, counter-clockwise to a reader (y down).
inline Vec2d third_corner(const Vec2d& a, const Vec2d& b, double da, double db) {
  const double len = std::hypot(b[0] - a[0], b[1] - a[1]);
  const Vec2d d{(b[0] - a[0]) / len, (b[1] - a[1]) / len};
  const double x = (len * len + da * da - db * db) / (2 * len);
  const double h = std::sqrt(std::max(0.0, da * da - x * x));
  return {a[0] + x * d[0] + h * d[1], a[1] + x * d[1] - h * d[0]};
}

/// Lays each piece out breadth first from its first face (the tree edges are folds, every other
/// edge a cut), puts it at its place, then one tab per cut edge on the side of its lower face.
inline Net lay_out(const mesh::TriMesh& paper, const std::vector<PiecePlan>& plans, double tab_mm = 4) {
  Net net;
  const std::size_t n = paper.triangles.size();
  net.corners.resize(n);
  net.face_piece.assign(n, -1);
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::vector<std::uint32_t>> edge_faces;
  for (std::uint32_t f = 0; f < n; ++f)
    for (int k = 0; k < 3; ++k) {
      auto a = paper.triangles[f][k], b = paper.triangles[f][(k + 1) % 3];
      edge_faces[{std::min(a, b), std::max(a, b)}].push_back(f);
    }
  std::set<std::pair<std::uint32_t, std::uint32_t>> folds;
  for (std::size_t p = 0; p < plans.size(); ++p) {
    for (std::uint32_t f : plans[p].faces) net.face_piece[f] = static_cast<int>(p);
    net.pieces.push_back({static_cast<int>(p) + 1, plans[p].faces, plans[p].page});
    net.pages = std::max(net.pages, plans[p].page);
    std::vector<bool> placed(n, false);
    const std::uint32_t root = plans[p].faces[0];
    const auto& t = paper.triangles[root];
    const Vec2d a{0, 0}, b{length3(paper, t[0], t[1]), 0};
    net.corners[root] = {a, b, third_corner(a, b, length3(paper, t[0], t[2]), length3(paper, t[1], t[2]))};
    placed[root] = true;
    std::queue<std::uint32_t> todo;
    todo.push(root);
    while (!todo.empty()) {
      const std::uint32_t f = todo.front();
      todo.pop();
      for (int k = 0; k < 3; ++k) {
        const auto u = paper.triangles[f][k], v = paper.triangles[f][(k + 1) % 3];
        for (std::uint32_t g : edge_faces[{std::min(u, v), std::max(u, v)}]) {
          if (g == f || placed[g] || net.face_piece[g] != static_cast<int>(p)) continue;
          const auto& tg = paper.triangles[g];
          int j = 0;
          while (tg[j] != v) ++j;  // g runs v -> u
          std::array<Vec2d, 3> c{};
          c[j] = net.corners[f][(k + 1) % 3];
          c[(j + 1) % 3] = net.corners[f][k];
          c[(j + 2) % 3] = third_corner(c[j], c[(j + 1) % 3], length3(paper, tg[j], tg[(j + 2) % 3]),
                                        length3(paper, tg[(j + 1) % 3], tg[(j + 2) % 3]));
          net.corners[g] = c;
          placed[g] = true;
          folds.insert({std::min(u, v), std::max(u, v)});
          todo.push(g);
        }
      }
    }
    double min_x = 1e300, min_y = 1e300;
    for (std::uint32_t f : plans[p].faces)
      for (const Vec2d& c : net.corners[f]) min_x = std::min(min_x, c[0]), min_y = std::min(min_y, c[1]);
    for (std::uint32_t f : plans[p].faces)
      for (Vec2d& c : net.corners[f]) c = {c[0] - min_x + plans[p].at[0], c[1] - min_y + plans[p].at[1]};
  }
  int label = 0;
  for (const auto& [key, faces] : edge_faces) {
    papercraft::NetEdge e;
    e.vertices = {key.first, key.second};
    e.faces = {faces[0], faces[1]};
    e.kind = folds.count(key) ? papercraft::EdgeKind::mountain : papercraft::EdgeKind::cut;
    if (e.kind == papercraft::EdgeKind::cut) {
      e.label = ++label;
      const std::uint32_t f = std::min(faces[0], faces[1]);
      int k = 0;
      while (sorted(paper.triangles[f][k], paper.triangles[f][(k + 1) % 3]) != key) ++k;
      const Vec2d a = net.corners[f][k], b = net.corners[f][(k + 1) % 3];
      const double len = std::hypot(b[0] - a[0], b[1] - a[1]);
      const Vec2d d{(b[0] - a[0]) / len, (b[1] - a[1]) / len};
      const Vec2d out{-d[1], d[0]};  // the face lies at -out (its corners run counter-clockwise to a reader)
      const double inset = std::min(1.5 * tab_mm, 0.3 * len);
      net.tabs.push_back({static_cast<std::uint32_t>(net.edges.size()),
                          f,
                          {a,
                           b,
                           {b[0] + out[0] * tab_mm - d[0] * inset, b[1] + out[1] * tab_mm - d[1] * inset},
                           {a[0] + out[0] * tab_mm + d[0] * inset, a[1] + out[1] * tab_mm + d[1] * inset}}});
    }
    net.edges.push_back(e);
  }
  return net;
}

/// Tetrahedron, one piece on page 1.
inline Net tetrahedron_net(const mesh::TriMesh& paper) { return lay_out(paper, {{{0, 1, 2, 3}, 1, {40, 40}}}); }

/// Cube: one piece per square, three on each of two pages.
inline Net cube_net(const mesh::TriMesh& paper) {
  std::vector<PiecePlan> plans;
  for (std::uint32_t q = 0; q < 6; ++q) plans.push_back({{2 * q, 2 * q + 1}, q < 3 ? 1 : 2, {30, 30 + 70.0 * (q % 3)}});
  return lay_out(paper, plans);
}

/// The files `edutainer unfold` writes, as the checker reads them (no print layer, no PDF).
/// Labels: each cut edge's number inside both of its faces, 2 mm from the edge's midpoint.
inline void write_net_files(const std::filesystem::path& dir, const mesh::TriMesh& paper, const Net& net) {
  std::filesystem::create_directories(dir);
  {
    std::ofstream o(dir / "paper.obj");
    for (const auto& p : paper.positions) o << fmt::format("v {} {} {}\n", p[0], p[1], p[2]);
    for (const auto& t : paper.triangles) o << fmt::format("f {} {} {}\n", t[0] + 1, t[1] + 1, t[2] + 1);
  }
  std::vector<int> page_of(paper.triangles.size());
  for (std::size_t f = 0; f < page_of.size(); ++f) page_of[f] = net.pieces[net.face_piece[f]].page;
  {
    std::ofstream o(dir / "net.obj");
    for (const auto& c : net.corners)
      for (const Vec2d& p : c) o << fmt::format("v {:.6f} {:.6f} 0\n", p[0], p[1]);
    int group = 0;
    for (std::size_t f = 0; f < net.corners.size(); ++f) {
      if (page_of[f] != group) o << fmt::format("g page-{}\n", group = page_of[f]);
      o << fmt::format("f {} {} {}\n", 3 * f + 1, 3 * f + 2, 3 * f + 3);
    }
  }
  for (int page = 1; page <= net.pages; ++page) {
    std::string tabs, labels;
    for (const auto& tab : net.tabs) {
      if (page_of[tab.face] != page) continue;
      std::string pts;
      for (const Vec2d& p : tab.polygon) pts += fmt::format("{:.6f},{:.6f} ", p[0], p[1]);
      tabs += fmt::format("    <polygon points=\"{}\"/>\n", pts);
    }
    for (const auto& e : net.edges) {
      if (e.kind != papercraft::EdgeKind::cut) continue;
      for (std::uint32_t f : e.faces) {
        if (page_of[f] != page) continue;
        const auto& t = paper.triangles[f];
        int k = 0;
        while (sorted(t[k], t[(k + 1) % 3]) != sorted(e.vertices[0], e.vertices[1])) ++k;
        const Vec2d a = net.corners[f][k], b = net.corners[f][(k + 1) % 3], c = net.corners[f][(k + 2) % 3];
        const Vec2d m{(a[0] + b[0]) / 2, (a[1] + b[1]) / 2};
        const double l = std::hypot(c[0] - m[0], c[1] - m[1]);
        labels += fmt::format("    <text x=\"{:.4f}\" y=\"{:.4f}\">{}</text>\n", m[0] + (c[0] - m[0]) * 2 / l,
                              m[1] + (c[1] - m[1]) * 2 / l, e.label);
      }
    }
    std::ofstream o(dir / fmt::format("net-{}.svg", page));
    o << fmt::format(
             "<?xml version=\"1.0\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" "
             "xmlns:inkscape=\"http://www.inkscape.org/namespaces/inkscape\" width=\"{}mm\" height=\"{}mm\" "
             "viewBox=\"0 0 {} {}\">\n",
             net.sheet.width_mm, net.sheet.height_mm, net.sheet.width_mm, net.sheet.height_mm)
      << "  <g id=\"cut\" inkscape:groupmode=\"layer\"/>\n"
      << "  <g id=\"tabs\" inkscape:groupmode=\"layer\" inkscape:label=\"tabs\">\n"
      << tabs << "  </g>\n"
      << "  <g id=\"labels\" inkscape:groupmode=\"layer\" inkscape:label=\"labels\">\n"
      << labels << "    <text x=\"100\" y=\"150\">P1</text>\n  </g>\n</svg>\n";
  }
}

}  // namespace ae::test
