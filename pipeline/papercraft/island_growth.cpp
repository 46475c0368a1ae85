// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/papercraft/island_growth.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <unordered_map>

#include "pipeline/papercraft/overlap_2d.h"
#include "pipeline/papercraft/tabs.h"

namespace ae::papercraft {
namespace {

constexpr int kCellBits = 21;  // per axis in the broad-phase key; the rest holds the island id
constexpr std::int64_t kCellOffset = std::int64_t{1} << (kCellBits - 1);
constexpr double kCoincidentMm = 1e-6;  // two copies of an edge this close are the same place

struct Element {
  IPoly poly;
  IBox box;
  std::uint32_t island = 0;
};

struct Island {
  std::vector<std::uint32_t> faces, tabs;
  std::vector<Vec2d> hull;  // of its faces
};

/// A rotation and translation of the plane (no mirror: both islands keep the printed side up).
struct Rigid {
  double c = 1, s = 0, tx = 0, ty = 0;
  [[nodiscard]] Vec2d operator()(const Vec2d& p) const { return {c * p[0] - s * p[1] + tx, s * p[0] + c * p[1] + ty}; }
};

/// The motion taking segment (bu, bv) onto (au, av) (equal lengths up to rounding), midpoint onto midpoint.
Rigid along_edge(const Vec2d& au, const Vec2d& av, const Vec2d& bu, const Vec2d& bv) {
  const double ax = av[0] - au[0], ay = av[1] - au[1], bx = bv[0] - bu[0], by = bv[1] - bu[1];
  double c = ax * bx + ay * by, s = bx * ay - by * ax;
  const double l = std::hypot(c, s);
  c /= l;
  s /= l;
  Rigid t{c, s, 0, 0};
  const Vec2d mb = t({(bu[0] + bv[0]) / 2, (bu[1] + bv[1]) / 2});
  t.tx = (au[0] + av[0]) / 2 - mb[0];
  t.ty = (au[1] + av[1]) / 2 - mb[1];
  return t;
}

double distance(const Vec2d& a, const Vec2d& b) { return std::hypot(a[0] - b[0], a[1] - b[1]); }

class Grower {
 public:
  explicit Grower(const GrowthInput& input)
      : in_{input},
        topo_{*input.topology},
        tri_{*input.triangles},
        cell_{std::max(1.0, std::round(input.cell_mm * kSnapPerMm))} {
    std::uint32_t vertices = 0;
    for (const NetEdge& e : topo_.edges) vertices = std::max(vertices, e.vertices[1] + 1);
    vertex_start_.assign(vertices + 1, 0);
    for (const NetEdge& e : topo_.edges) ++vertex_start_[e.vertices[0] + 1], ++vertex_start_[e.vertices[1] + 1];
    std::partial_sum(vertex_start_.begin(), vertex_start_.end(), vertex_start_.begin());
    vertex_edges_.resize(vertex_start_.back());
    std::vector<std::uint32_t> fill(vertex_start_.begin(), vertex_start_.end() - 1);
    for (std::uint32_t i = 0; i < topo_.edges.size(); ++i)
      for (std::uint32_t v : topo_.edges[i].vertices) vertex_edges_[fill[v]++] = i;
    defect_deg_.assign(vertices, 360.0);
    for (std::size_t f = 0; f < tri_.size(); ++f)
      for (std::size_t k = 0; k < 3; ++k) {
        const auto& c = in_.canonical[f];
        const Vec2d& p = c[k];
        const Vec2d& q = c[(k + 1) % 3];
        const Vec2d& r = c[(k + 2) % 3];
        const double angle = std::atan2(std::abs((q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0])),
                                        (q[0] - p[0]) * (r[0] - p[0]) + (q[1] - p[1]) * (r[1] - p[1]));
        defect_deg_[tri_[f][k]] -= angle * 180.0 / 3.14159265358979323846;
      }
  }

  Growth run(const std::vector<std::uint32_t>& order,
             const std::vector<std::pair<std::uint32_t, std::uint32_t>>& forced) {
    const auto faces = static_cast<std::uint32_t>(tri_.size());
    const std::size_t edges = topo_.edges.size();
    g_.corners = in_.canonical;
    g_.island.resize(faces);
    std::iota(g_.island.begin(), g_.island.end(), 0U);
    g_.joined.assign(edges, 0);
    forced_.assign(edges, 0);
    has_tab_.assign(edges, 0);
    slot_.assign(faces, 0);
    islands_.resize(faces);
    elems_.resize(faces);
    for (std::uint32_t f = 0; f < faces; ++f) {
      islands_[f].faces = {f};
      islands_[f].hull = convex_hull({g_.corners[f][0], g_.corners[f][1], g_.corners[f][2]});
      elems_[f] = face_element(g_.corners[f], f);
    }
    cells_.reserve(8 * faces);
    for (std::uint32_t f = 0; f < faces; ++f) insert(f);
    for (const auto& [edge, face] : forced) {
      forced_[edge] = 1;
      const std::uint8_t side = side_of(edge, face);
      PlacedTab tab{edge, face, side, tab_shapes(edge_length(edge), in_.tab_mm)[0], {}};
      tab.polygon = tab_polygon(g_.corners[face], side, tab.shape);
      add_tab(tab, face);
    }
    for (std::uint32_t e : order)
      if (!forced_[e] && !g_.joined[e]) try_join(e);
    for (std::uint32_t e : order)
      if (!g_.joined[e] && !has_tab_[e] && !place_final_tab(e)) g_.failed_edges.push_back(e);
    for (std::uint32_t f = 0; f < faces; ++f)
      if (g_.island[f] == f) {
        ++g_.islands;
        g_.largest = std::max(g_.largest, islands_[f].faces.size());
      }
    return std::move(g_);
  }

 private:
  // ---- geometry helpers ----
  Element face_element(const std::array<Vec2d, 3>& c, std::uint32_t island) const {
    Element el;
    el.poly = snap_poly(c.data(), 3);
    el.box = box_of(el.poly);
    el.island = island;
    return el;
  }
  static Element tab_element(const std::array<Vec2d, 4>& p, std::uint32_t island) {
    Element el;
    el.poly = snap_poly(p.data(), 4);
    el.box = box_of(el.poly);
    el.island = island;
    return el;
  }
  static std::array<Vec2d, 4> tab_polygon(const std::array<Vec2d, 3>& c, std::uint8_t side, const TabShape& shape) {
    return tab_trapezoid(c[side], c[(side + 1) % 3], c[(side + 2) % 3], shape);
  }
  std::uint8_t side_of(std::uint32_t edge, std::uint32_t face) const {
    return topo_.edges[edge].faces[0] == face ? topo_.edge_sides[edge][0] : topo_.edge_sides[edge][1];
  }
  std::uint32_t mate(std::uint32_t edge, std::uint32_t face) const {
    return topo_.edges[edge].faces[0] == face ? topo_.edges[edge].faces[1] : topo_.edges[edge].faces[0];
  }
  double edge_length(std::uint32_t edge) const {
    const auto& c = in_.canonical[topo_.edges[edge].faces[0]];
    const std::uint8_t s = topo_.edge_sides[edge][0];
    return distance(c[s], c[(s + 1) % 3]);
  }
  /// Blender's rule: the face with the smaller area / perimeter ratio carries the tab first.
  std::array<std::uint32_t, 2> tab_faces(std::uint32_t edge) const {
    auto ratio = [&](std::uint32_t f) {
      const auto& c = in_.canonical[f];
      const double area =
          std::abs((c[1][0] - c[0][0]) * (c[2][1] - c[0][1]) - (c[1][1] - c[0][1]) * (c[2][0] - c[0][0]));
      return area / (distance(c[0], c[1]) + distance(c[1], c[2]) + distance(c[2], c[0]));
    };
    const auto& f = topo_.edges[edge].faces;
    return ratio(f[1]) < ratio(f[0]) ? std::array<std::uint32_t, 2>{f[1], f[0]} : f;
  }

  // ---- broad phase: one hash of grid cells, keyed by island and cell ----
  void cell_range(const IBox& b, std::int64_t& x0, std::int64_t& y0, std::int64_t& x1, std::int64_t& y1) const {
    auto cell = [&](std::int64_t v) {
      const auto c = static_cast<std::int64_t>(std::floor(static_cast<double>(v) / cell_)) + kCellOffset;
      return std::clamp<std::int64_t>(c, 0, (std::int64_t{1} << kCellBits) - 1);
    };
    x0 = cell(b.min_x);
    y0 = cell(b.min_y);
    x1 = cell(b.max_x);
    y1 = cell(b.max_y);
  }
  static std::uint64_t key(std::uint32_t island, std::int64_t cx, std::int64_t cy) {
    return (static_cast<std::uint64_t>(island) << (2 * kCellBits)) | (static_cast<std::uint64_t>(cx) << kCellBits) |
           static_cast<std::uint64_t>(cy);
  }
  void insert(std::uint32_t id) {
    const Element& el = elems_[id];
    std::int64_t x0, y0, x1, y1;
    cell_range(el.box, x0, y0, x1, y1);
    for (std::int64_t x = x0; x <= x1; ++x)
      for (std::int64_t y = y0; y <= y1; ++y) cells_[key(el.island, x, y)].push_back(id);
  }
  /// Whether `probe` overlaps any element of `island` in the grid (stale entries of moved elements skip).
  bool hits_island(const Element& probe, std::uint32_t island) {
    if (stamp_.size() < elems_.size()) stamp_.resize(elems_.size() + 64, 0);
    ++query_;
    std::int64_t x0, y0, x1, y1;
    cell_range(probe.box, x0, y0, x1, y1);
    for (std::int64_t x = x0; x <= x1; ++x)
      for (std::int64_t y = y0; y <= y1; ++y) {
        const auto it = cells_.find(key(island, x, y));
        if (it == cells_.end()) continue;
        for (std::uint32_t id : it->second) {
          if (stamp_[id] == query_) continue;
          stamp_[id] = query_;
          const Element& o = elems_[id];
          if (o.island == island && boxes_overlap(o.box, probe.box) && interiors_overlap(o.poly, probe.poly))
            return true;
        }
      }
    return false;
  }
  static bool hits_any(const Element& probe, const std::vector<Element>& others) {
    for (const Element& o : others)
      if (boxes_overlap(o.box, probe.box) && interiors_overlap(o.poly, probe.poly)) return true;
    return false;
  }

  void add_tab(const PlacedTab& tab, std::uint32_t island) {
    const auto id = static_cast<std::uint32_t>(tri_.size() + g_.tabs.size());
    g_.tabs.push_back(tab);
    elems_.push_back(tab_element(tab.polygon, island));
    islands_[island].tabs.push_back(id);
    has_tab_[tab.edge] = 1;
    insert(id);
  }

  // ---- joining ----
  void try_join(std::uint32_t e) {
    const NetEdge& edge = topo_.edges[e];
    std::uint32_t fa = edge.faces[0], fb = edge.faces[1];
    std::uint32_t a = g_.island[fa], b = g_.island[fb];
    if (a == b) return;
    if (islands_[b].faces.size() > islands_[a].faces.size() ||
        (islands_[b].faces.size() == islands_[a].faces.size() && b < a)) {
      std::swap(fa, fb);
      std::swap(a, b);
    }
    const std::uint8_t sa = side_of(e, fa), sb = side_of(e, fb);
    const std::uint32_t u = tri_[fa][sa], v = tri_[fa][(sa + 1) % 3];
    const Vec2d au = g_.corners[fa][sa], av = g_.corners[fa][(sa + 1) % 3];
    const Vec2d bv = g_.corners[fb][sb], bu = g_.corners[fb][(sb + 1) % 3];
    if (leaves_narrow_wedge(u, e, a, b) || leaves_narrow_wedge(v, e, a, b)) return;
    const Rigid t = along_edge(au, av, bu, bv);
    Island& A = islands_[a];
    const Island& B = islands_[b];

    // Page first: cheap, and it only needs the hulls.
    std::vector<Vec2d> points = A.hull;
    for (const Vec2d& p : B.hull) points.push_back(t(p));
    std::vector<Vec2d> hull = convex_hull(std::move(points));
    if (!fits_rectangle(hull, in_.fit_width, in_.fit_height)) return;

    // Move B's faces; the shared copies of u and v become A's exactly, so the faces meet edge to edge.
    moved_.resize(B.faces.size());
    moved_elems_.clear();
    for (std::size_t i = 0; i < B.faces.size(); ++i) {
      const std::uint32_t g = B.faces[i];
      for (int k = 0; k < 3; ++k) {
        const Vec2d& p = g_.corners[g][static_cast<std::size_t>(k)];
        Vec2d q = t(p);
        if (tri_[g][static_cast<std::size_t>(k)] == u && p == bu) q = au;
        if (tri_[g][static_cast<std::size_t>(k)] == v && p == bv) q = av;
        moved_[i][static_cast<std::size_t>(k)] = q;
      }
      slot_[g] = static_cast<std::uint32_t>(i);
      moved_elems_.push_back(face_element(moved_[i], a));
      if (hits_island(moved_elems_.back(), a)) return;
    }
    moved_tabs_.clear();
    for (std::uint32_t id : B.tabs) {
      const PlacedTab& tab = g_.tabs[id - tri_.size()];
      moved_tabs_.push_back(tab_polygon(moved_[slot_[tab.face]], tab.side, tab.shape));
      moved_elems_.push_back(tab_element(moved_tabs_.back(), a));
      if (hits_island(moved_elems_.back(), a)) return;
    }

    // Cut edges this join closes inside the island: glued where both copies coincide, else a tab now.
    closed_.clear();
    new_tabs_.clear();
    new_tab_elems_.clear();
    for (std::size_t i = 0; i < B.faces.size(); ++i) {
      const std::uint32_t g = B.faces[i];
      for (std::uint8_t s = 0; s < 3; ++s) {
        const std::uint32_t e2 = topo_.face_edges[g][s];
        if (e2 == e || g_.joined[e2] || has_tab_[e2]) continue;
        const std::uint32_t h = mate(e2, g);
        if (g_.island[h] != a) continue;
        if (copies_coincide(moved_[i], g, s, h)) {
          closed_.push_back(e2);
          continue;
        }
        if (!place_closing_tab(e2, g, i)) return;
      }
    }

    // Accept.
    for (std::size_t i = 0; i < B.faces.size(); ++i) {
      const std::uint32_t g = B.faces[i];
      g_.corners[g] = moved_[i];
      g_.island[g] = a;
      elems_[g] = moved_elems_[i];
      insert(g);
    }
    for (std::size_t j = 0; j < B.tabs.size(); ++j) {
      const std::uint32_t id = B.tabs[j];
      g_.tabs[id - tri_.size()].polygon = moved_tabs_[j];
      elems_[id] = moved_elems_[B.faces.size() + j];
      insert(id);
    }
    A.faces.insert(A.faces.end(), B.faces.begin(), B.faces.end());
    A.tabs.insert(A.tabs.end(), B.tabs.begin(), B.tabs.end());
    A.hull = std::move(hull);
    islands_[b] = Island{};
    g_.joined[e] = 1;
    for (std::uint32_t e2 : closed_) g_.joined[e2] = 1;
    for (const PlacedTab& tab : new_tabs_) add_tab(tab, a);
  }

  /// Whether joining e would close the fan around vertex w except one cut edge, leaving a wedge as
  /// wide as w's angle defect: below the tab's side angle no tab fits there at any height, so the
  /// closing-tab test would refuse the join anyway (this only answers it before anything moves).
  bool leaves_narrow_wedge(std::uint32_t w, std::uint32_t e, std::uint32_t a, std::uint32_t b) const {
    if (defect_deg_[w] >= kTabSideDeg - 1) return false;
    int cuts = 0;
    std::uint32_t leaf = 0;
    for (std::uint32_t i = vertex_start_[w]; i < vertex_start_[w + 1]; ++i) {
      const std::uint32_t e2 = vertex_edges_[i];
      for (std::uint32_t f : topo_.edges[e2].faces)
        if (g_.island[f] != a && g_.island[f] != b) return false;
      if (e2 != e && !g_.joined[e2]) ++cuts, leaf = e2;
    }
    if (cuts != 1) return false;
    // The lowest candidate starts half way along the leaf edge, its near top corner must stay inside
    // the wedge: h <= (L/2 + h / tan(side)) * tan(defect). 10 % margin: this only ever refuses early.
    const double length = edge_length(leaf);
    const double h = kTabShrink.back() * full_tab_height(length / 2, in_.tab_mm);
    const double rad = 3.14159265358979323846 / 180.0;
    return h > 1.1 * (length / 2 + h / std::tan(kTabSideDeg * rad)) * std::tan(std::max(0.0, defect_deg_[w]) * rad);
  }

  bool copies_coincide(const std::array<Vec2d, 3>& moved_g, std::uint32_t g, std::uint8_t s, std::uint32_t h) const {
    for (int k = 0; k < 2; ++k) {
      const std::uint32_t vert = tri_[g][(s + k) % 3];
      const auto& th = tri_[h];
      const std::size_t c = static_cast<std::size_t>(std::find(th.begin(), th.end(), vert) - th.begin());
      if (distance(moved_g[(s + k) % 3], g_.corners[h][c]) > kCoincidentMm) return false;
    }
    return true;
  }

  /// A tab for cut edge e2 between moved face g (slot i of B) and face h of A: every shrink step on
  /// the preferred side, then on the other; checked against A, moved B and this join's other new tabs.
  bool place_closing_tab(std::uint32_t e2, std::uint32_t g, std::size_t i) {
    const std::uint32_t island = g_.island[mate(e2, g)];
    const auto shapes = tab_shapes(edge_length(e2), in_.tab_mm);
    for (std::uint32_t face : tab_faces(e2)) {
      const std::uint8_t side = side_of(e2, face);
      const std::array<Vec2d, 3>& c = face == g ? moved_[i] : g_.corners[face];
      for (const TabShape& shape : shapes) {
        PlacedTab tab{e2, face, side, shape, tab_polygon(c, side, shape)};
        const Element el = tab_element(tab.polygon, island);
        if (hits_island(el, island) || hits_any(el, moved_elems_) || hits_any(el, new_tab_elems_)) continue;
        new_tabs_.push_back(tab);
        new_tab_elems_.push_back(el);
        return true;
      }
    }
    return false;
  }

  /// A tab for a cut edge between two islands, on whichever side it fits.
  bool place_final_tab(std::uint32_t e) {
    const auto shapes = tab_shapes(edge_length(e), in_.tab_mm);
    for (std::uint32_t face : tab_faces(e)) {
      const std::uint8_t side = side_of(e, face);
      const std::uint32_t island = g_.island[face];
      for (const TabShape& shape : shapes) {
        PlacedTab tab{e, face, side, shape, tab_polygon(g_.corners[face], side, shape)};
        if (hits_island(tab_element(tab.polygon, island), island)) continue;
        add_tab(tab, island);
        return true;
      }
    }
    return false;
  }

  const GrowthInput& in_;
  const MeshTopology& topo_;
  const std::vector<std::array<std::uint32_t, 3>>& tri_;
  const double cell_;  // grid units (1e-6 mm) per broad-phase cell
  Growth g_;
  std::vector<Element> elems_;  // faces 0..F-1, then tab k at F + k
  std::vector<Island> islands_;
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> cells_;
  std::vector<std::uint32_t> stamp_;
  std::uint32_t query_ = 0;
  std::vector<std::uint8_t> forced_, has_tab_;
  std::vector<std::uint32_t> vertex_start_, vertex_edges_;  // edges around each vertex (CSR)
  std::vector<double> defect_deg_;                          // 360° less the face angles at each vertex
  // Scratch of one join attempt.
  std::vector<std::array<Vec2d, 3>> moved_;
  std::vector<Element> moved_elems_, new_tab_elems_;
  std::vector<std::array<Vec2d, 4>> moved_tabs_;
  std::vector<std::uint32_t> closed_;
  std::vector<PlacedTab> new_tabs_;
  std::vector<std::uint32_t> slot_;  // per face of B: its index in moved_
};

}  // namespace

Growth grow_islands(const GrowthInput& input, const std::vector<std::uint32_t>& edge_order,
                    const std::vector<std::pair<std::uint32_t, std::uint32_t>>& forced) {
  return Grower{input}.run(edge_order, forced);
}

Growth grow_with_tabs(const GrowthInput& input, const std::vector<std::uint32_t>& edge_order) {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> forced;
  for (;;) {
    Growth g = grow_islands(input, edge_order, forced);
    if (g.failed_edges.empty()) return g;
    // Each round cuts at least one more edge with its tab reserved from the start, where a tab always
    // fits (three 55° tabs never meet around one triangle), so this ends.
    for (std::uint32_t e : g.failed_edges) {
      const NetEdge& edge = input.topology->edges[e];
      forced.emplace_back(e, edge.faces[0]);
    }
  }
}

}  // namespace ae::papercraft
