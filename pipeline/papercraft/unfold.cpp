// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/papercraft/unfold.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <optional>

#include "pipeline/papercraft/island_growth.h"
#include "pipeline/papercraft/overlap_2d.h"
#include "pipeline/papercraft/single_piece.h"
#include "pipeline/papercraft/tabs.h"
#include "pipeline/papercraft/topology.h"

namespace ae::papercraft {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kAxisWeight = 0.2;  // measured on icospheres: 44 -> 17 pieces at 320 faces, 268 -> 87 at 5120
constexpr double kMinTabMm = 0.1;
constexpr std::size_t kPolishMaxFaces = 200;             // without --single-piece: search steps up to this size
constexpr std::size_t kPolishWork = 4000;                // steps x faces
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
  if (o.tab_mm < kMinTabMm)
    return fail(ErrorKind::invalid_input,
                fmt::format("tab height {:g} mm is below {:g} mm, too small to glue", o.tab_mm, kMinTabMm));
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

/// Blender's order: flat and convex folds first (half weight), concave ones last, long edges earlier;
/// then edges running along `axis` (z: the patient's long axis) before those around it, so pieces grow
/// as bands around it whose vertices keep two cut edges each (a vertex with one cut edge leaves a wedge as
/// narrow as its angle defect, where no tab fits).
std::vector<std::uint32_t> edge_order(const mesh::TriMesh& m, int axis, const MeshTopology& topo,
                                      const std::vector<std::array<Vec2d, 3>>& canonical) {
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
    const auto& pa = m.positions[topo.edges[e].vertices[0]];
    const auto& pb = m.positions[topo.edges[e].vertices[1]];
    const double dz = std::abs(double{pb[axis]} - pa[axis]) / length3(pa, pb);
    priority[e] = (angle >= 0 ? 0.5 * angle / kPi : -angle / kPi) - 0.05 * length[e] / mean - kAxisWeight * dz;
  }
  std::vector<std::uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0U);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::uint32_t a, std::uint32_t b) { return priority[a] < priority[b]; });
  return order;
}

/// A rotation and translation of a piece: q -> (c·x − s·y + tx, s·x + c·y + ty).
struct Frame {
  double c = 1, s = 0, tx = 0, ty = 0;
  [[nodiscard]] Vec2d operator()(const Vec2d& q) const { return {c * q[0] - s * q[1] + tx, s * q[0] + c * q[1] + ty}; }
};

/// The frame that puts a piece upright in the w x h printable area (box from (0, 0)), smallest box
/// first, among rotations laying an edge of its faces' hull (the one growing checked, with room for
/// the tabs) or of its whole outline's hull horizontal. Nothing when none fits.
std::optional<Frame> upright_frame(const std::vector<Vec2d>& face_hull, const std::vector<Vec2d>& outline_hull,
                                   double w, double h) {
  std::vector<double> angles{0};
  for (const auto* hull : {&face_hull, &outline_hull})
    for (std::size_t i = 0; i < hull->size(); ++i) {
      const Vec2d& a = (*hull)[i];
      const Vec2d& b = (*hull)[(i + 1) % hull->size()];
      angles.push_back(-std::atan2(b[1] - a[1], b[0] - a[0]));
    }
  std::optional<Frame> best;
  double best_area = 0;
  for (double angle : angles)
    for (int quarter = 0; quarter < 2; ++quarter) {
      Frame f{std::cos(angle + quarter * kPi / 2), std::sin(angle + quarter * kPi / 2), 0, 0};
      double lo_x = 1e300, lo_y = 1e300, hi_x = -1e300, hi_y = -1e300;
      for (const Vec2d& q : outline_hull) {
        const Vec2d r = f(q);
        lo_x = std::min(lo_x, r[0]), lo_y = std::min(lo_y, r[1]), hi_x = std::max(hi_x, r[0]),
        hi_y = std::max(hi_y, r[1]);
      }
      const double area = (hi_x - lo_x) * (hi_y - lo_y);
      if (hi_x - lo_x > w || hi_y - lo_y > h || (best && area >= best_area)) continue;
      f.tx = -lo_x;
      f.ty = -lo_y;
      best = f;
      best_area = area;
    }
  return best;
}

/// The Net from a finished growth: pieces largest first, corners and tabs moved so each piece's box
/// starts at (0, 0) upright in the printable area, every cut edge labelled and given its tab.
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

  // Piece-local frames: each piece turned upright inside the printable area, its box from (0, 0).
  const std::size_t pieces = net.pieces.size();
  std::vector<std::vector<Vec2d>> face_points(pieces), outline(pieces);
  for (std::uint32_t f = 0; f < faces; ++f) {
    const auto p = static_cast<std::size_t>(net.face_piece[f]);
    face_points[p].insert(face_points[p].end(), net.corners[f].begin(), net.corners[f].end());
  }
  for (std::size_t p = 0; p < pieces; ++p) outline[p] = face_points[p];
  for (const Tab& t : net.tabs) {
    const auto p = static_cast<std::size_t>(net.face_piece[t.face]);
    outline[p].insert(outline[p].end(), t.polygon.begin(), t.polygon.end());
  }
  const double w = options.sheet.width_mm - 2 * options.sheet.margin_mm;
  const double h = options.sheet.height_mm - 2 * options.sheet.margin_mm;
  std::vector<Frame> frames(pieces);
  for (std::size_t p = 0; p < pieces; ++p) {
    const std::optional<Frame> frame = upright_frame(convex_hull(face_points[p]), convex_hull(outline[p]), w, h);
    if (!frame)
      return fail(
          ErrorKind::invalid_input,
          fmt::format("piece {} with its tabs does not fit the printable area of {} ({:g} x {:g} mm); try smaller tabs",
                      p + 1, options.sheet.name, w, h));
    frames[p] = *frame;
  }
  for (std::uint32_t f = 0; f < faces; ++f)
    for (Vec2d& q : net.corners[f]) q = frames[static_cast<std::size_t>(net.face_piece[f])](q);
  for (Tab& t : net.tabs)
    for (Vec2d& q : t.polygon) q = frames[static_cast<std::size_t>(net.face_piece[t.face])](q);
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

  // Bands around z, then y, then x: the fewest pieces (then the largest largest piece) is kept.
  std::vector<std::uint32_t> order = edge_order(paper, 2, *topo, input.canonical);
  Growth growth = grow_with_tabs(input, order);
  for (int axis : {1, 0}) {
    std::vector<std::uint32_t> other = edge_order(paper, axis, *topo, input.canonical);
    Growth g = grow_with_tabs(input, other);
    if (g.islands < growth.islands || (g.islands == growth.islands && g.largest > growth.largest)) {
      growth = std::move(g);
      order = std::move(other);
    }
  }
  if (growth.islands > 1 && (options.single_piece || paper.triangles.size() <= kPolishMaxFaces)) {
    SinglePieceSearch search;
    search.seed = options.seed;
    if (options.single_piece) {
      search.time_budget_s = options.time_budget_s;
    } else {
      // Small meshes (the paper mesh is 48 faces by default) get a few search steps for free: a
      // fixed count, so the net stays deterministic; a few milliseconds.
      search.time_budget_s = 1e9;
      search.max_iterations = static_cast<int>(kPolishWork / paper.triangles.size());
    }
    growth = search_single_piece(input, order, search);
  }
  auto net = make_net(growth, *topo, options);
  if (net) net->face_vertices = paper.triangles;  // the writers tell each face's sides apart by them
  return net;
}

}  // namespace ae::papercraft
