// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/papercraft/unfold.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "pipeline/papercraft/island_growth.h"
#include "pipeline/papercraft/overlap_2d.h"
#include "pipeline/papercraft/single_piece.h"
#include "pipeline/papercraft/tabs.h"
#include "pipeline/papercraft/topology.h"

namespace ae::papercraft {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr std::size_t kMaxFaces = std::size_t{1} << 22;  // island ids in the broad-phase key

Status check_options(const UnfoldOptions& o) {
  const Sheet& s = o.sheet;
  if (!std::isfinite(s.width_mm) || !std::isfinite(s.height_mm) || !std::isfinite(s.margin_mm) || s.width_mm <= 0 ||
      s.height_mm <= 0 || s.margin_mm < 0)
    return fail(ErrorKind::invalid_input, fmt::format("sheet {} of {:g} x {:g} mm with {:g} mm margins is not a sheet",
                                                      s.name, s.width_mm, s.height_mm, s.margin_mm));
  const double w = s.width_mm - 2 * s.margin_mm, h = s.height_mm - 2 * s.margin_mm;
  if (w <= 0 || h <= 0)
    return fail(ErrorKind::invalid_input,
                fmt::format("the {:g} mm margins leave no printable area on {} ({:g} x {:g} mm)", s.margin_mm, s.name,
                            s.width_mm, s.height_mm));
  if (!std::isfinite(o.tab_mm) || o.tab_mm <= 0)
    return fail(ErrorKind::invalid_input, fmt::format("tab height {:g} mm must be a positive number", o.tab_mm));
  if (o.tab_mm > std::min(w, h) / 4)
    return fail(ErrorKind::invalid_input,
                fmt::format("tab height {:g} mm is too large for the printable area {:g} x {:g} mm (at most {:g} mm)",
                            o.tab_mm, w, h, std::min(w, h) / 4));
  if (!std::isfinite(o.flat_fold_deg) || o.flat_fold_deg < 0 || o.flat_fold_deg >= 180)
    return fail(ErrorKind::invalid_input,
                fmt::format("flat fold angle {:g} degrees is not in [0, 180)", o.flat_fold_deg));
  if (!std::isfinite(o.time_budget_s) || o.time_budget_s < 0)
    return fail(ErrorKind::invalid_input,
                fmt::format("time budget {:g} s is not a non-negative number", o.time_budget_s));
  return ok();
}

double length3(const mesh::Vec3f& a, const mesh::Vec3f& b) {
  const double dx = double{b[0]} - a[0], dy = double{b[1]} - a[1], dz = double{b[2]} - a[2];
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

/// Each face's triangle in the plane from its three 3D edge lengths: corner 0 at the origin, corner 1
/// on +x, corner 2 below (negative y), so the corners run counter-clockwise for a reader of a y-down page.
std::array<Vec2d, 3> canonical_triangle(const mesh::TriMesh& m, const mesh::Triangle& t) {
  const double ab = length3(m.positions[t[0]], m.positions[t[1]]);
  const double ac = length3(m.positions[t[0]], m.positions[t[2]]);
  const double bc = length3(m.positions[t[1]], m.positions[t[2]]);
  const double x = (ab * ab + ac * ac - bc * bc) / (2 * ab);
  return {Vec2d{0, 0}, Vec2d{ab, 0}, Vec2d{x, -std::sqrt(std::max(0.0, ac * ac - x * x))}};
}

/// Blender's order: flat and convex folds first (half weight), concave ones last, long edges earlier.
std::vector<std::uint32_t> edge_order(const MeshTopology& topo, const std::vector<std::array<Vec2d, 3>>& canonical) {
  const std::size_t n = topo.edges.size();
  std::vector<double> length(n), priority(n);
  double mean = 0;
  for (std::size_t e = 0; e < n; ++e) {
    const auto& c = canonical[topo.edges[e].faces[0]];
    const std::uint8_t s = topo.edge_sides[e][0];
    length[e] = std::hypot(c[(s + 1) % 3][0] - c[s][0], c[(s + 1) % 3][1] - c[s][1]);
    mean += length[e] / static_cast<double>(n);
  }
  for (std::size_t e = 0; e < n; ++e) {
    const double angle = topo.edges[e].dihedral_deg * kPi / 180;
    priority[e] = (angle >= 0 ? 0.5 * angle / kPi : -angle / kPi) - 0.05 * length[e] / mean;
  }
  std::vector<std::uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0U);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::uint32_t a, std::uint32_t b) { return priority[a] < priority[b]; });
  return order;
}

/// The Net from a finished growth: pieces largest first, corners and tabs moved so each piece's box
/// starts at (0, 0), every cut edge labelled and given its tab.
Result<Net> make_net(const Growth& g, const MeshTopology& topo, const UnfoldOptions& options) {
  const std::size_t faces = g.corners.size();
  Net net;
  net.sheet = options.sheet;
  net.corners = g.corners;
  std::vector<std::vector<std::uint32_t>> by_island(faces);
  for (std::uint32_t f = 0; f < faces; ++f) by_island[g.island[f]].push_back(f);
  std::vector<std::uint32_t> islands;
  for (std::uint32_t i = 0; i < faces; ++i)
    if (!by_island[i].empty()) islands.push_back(i);
  std::stable_sort(islands.begin(), islands.end(),
                   [&](std::uint32_t a, std::uint32_t b) { return by_island[a].size() > by_island[b].size(); });
  std::vector<int> piece_of_island(faces, -1);
  net.face_piece.assign(faces, 0);
  for (std::size_t p = 0; p < islands.size(); ++p) {
    Piece piece;
    piece.number = static_cast<int>(p + 1);
    piece.faces = by_island[islands[p]];
    for (std::uint32_t f : piece.faces) net.face_piece[f] = static_cast<int>(p);
    piece_of_island[islands[p]] = static_cast<int>(p);
    net.pieces.push_back(std::move(piece));
  }
  int label = 0;
  net.edges = topo.edges;
  for (std::size_t e = 0; e < net.edges.size(); ++e)
    if (!g.joined[e]) {
      net.edges[e].kind = EdgeKind::cut;
      net.edges[e].label = ++label;
    }
  std::vector<PlacedTab> tabs = g.tabs;
  std::sort(tabs.begin(), tabs.end(), [](const PlacedTab& a, const PlacedTab& b) { return a.edge < b.edge; });
  for (const PlacedTab& t : tabs) net.tabs.push_back(Tab{t.edge, t.face, {t.polygon.begin(), t.polygon.end()}});
  if (net.tabs.size() != static_cast<std::size_t>(label))
    return fail(fmt::format("internal error: {} tabs for {} cut edges", net.tabs.size(), label));

  // Piece-local frames: each piece's bounding box (faces and tabs) starts at the origin.
  const std::size_t pieces = net.pieces.size();
  std::vector<Vec2d> low(pieces, Vec2d{1e300, 1e300});
  std::vector<std::vector<Vec2d>> outline(pieces);
  auto add = [&](std::size_t p, const Vec2d& q) {
    low[p] = {std::min(low[p][0], q[0]), std::min(low[p][1], q[1])};
    outline[p].push_back(q);
  };
  for (std::uint32_t f = 0; f < faces; ++f)
    for (const Vec2d& q : net.corners[f]) add(static_cast<std::size_t>(net.face_piece[f]), q);
  for (const Tab& t : net.tabs)
    for (const Vec2d& q : t.polygon) add(static_cast<std::size_t>(net.face_piece[t.face]), q);
  const double w = options.sheet.width_mm - 2 * options.sheet.margin_mm;
  const double h = options.sheet.height_mm - 2 * options.sheet.margin_mm;
  for (std::size_t p = 0; p < pieces; ++p)
    if (!fits_rectangle(convex_hull(outline[p]), w, h))
      return fail(
          ErrorKind::invalid_input,
          fmt::format("piece {} with its tabs does not fit the printable area of {} ({:g} x {:g} mm); try smaller tabs",
                      p + 1, options.sheet.name, w, h));
  for (std::uint32_t f = 0; f < faces; ++f)
    for (Vec2d& q : net.corners[f]) {
      const Vec2d& o = low[static_cast<std::size_t>(net.face_piece[f])];
      q = {q[0] - o[0], q[1] - o[1]};
    }
  for (Tab& t : net.tabs)
    for (Vec2d& q : t.polygon) {
      const Vec2d& o = low[static_cast<std::size_t>(net.face_piece[t.face])];
      q = {q[0] - o[0], q[1] - o[1]};
    }
  return net;
}

}  // namespace

Result<Net> unfold(const mesh::TriMesh& paper, const UnfoldOptions& options) {
  AE_TRY(check_options(options), "cannot unfold");
  auto topo = build_topology(paper, options.flat_fold_deg);
  if (!topo) return std::move(topo).error();
  AE_TRY(check_faces_fit(paper, options.sheet), "the paper mesh cannot be unfolded");
  if (paper.triangles.size() >= kMaxFaces)
    return fail(ErrorKind::invalid_input, fmt::format("the paper mesh has {} faces, the unfolder takes fewer than {}",
                                                      paper.triangles.size(), kMaxFaces));

  GrowthInput input;
  input.topology = &*topo;
  input.triangles = &paper.triangles;
  input.canonical.reserve(paper.triangles.size());
  double longest = 0, total = 0;
  for (const auto& t : paper.triangles) {
    input.canonical.push_back(canonical_triangle(paper, t));
    const auto& c = input.canonical.back();
    for (int k = 0; k < 3; ++k) {
      const double l = std::hypot(c[static_cast<std::size_t>((k + 1) % 3)][0] - c[static_cast<std::size_t>(k)][0],
                                  c[static_cast<std::size_t>((k + 1) % 3)][1] - c[static_cast<std::size_t>(k)][1]);
      longest = std::max(longest, l);
      total += l;
    }
  }
  // Tabs reach at most their height beyond the faces' hull, so faces that fit the area less that on
  // every side fit with their tabs, in the same rotation.
  const double tab_reach = full_tab_height(longest, options.tab_mm);
  input.fit_width = options.sheet.width_mm - 2 * options.sheet.margin_mm - 2 * tab_reach;
  input.fit_height = options.sheet.height_mm - 2 * options.sheet.margin_mm - 2 * tab_reach;
  input.tab_mm = options.tab_mm;
  input.cell_mm = std::max(total / (3.0 * static_cast<double>(paper.triangles.size())), longest / 8);

  const std::vector<std::uint32_t> order = edge_order(*topo, input.canonical);
  Growth growth;
  if (options.single_piece) {
    SinglePieceSearch search;
    search.time_budget_s = options.time_budget_s;
    search.seed = options.seed;
    growth = search_single_piece(input, order, search);
  } else {
    growth = grow_with_tabs(input, order);
  }
  return make_net(growth, *topo, options);
}

}  // namespace ae::papercraft
