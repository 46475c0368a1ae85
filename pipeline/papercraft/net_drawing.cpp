// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/papercraft/net_drawing.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include <fmt/format.h>

namespace ae::papercraft {
namespace {

constexpr int kNone = -1;

double dist(const Vec2d& a, const Vec2d& b) { return std::hypot(a[0] - b[0], a[1] - b[1]); }
Vec2d mid(const Vec2d& a, const Vec2d& b) { return {(a[0] + b[0]) / 2, (a[1] + b[1]) / 2}; }

Segment side(const Net& net, std::uint32_t f, int k) {
  return {net.corners[f][static_cast<std::size_t>(k)], net.corners[f][static_cast<std::size_t>((k + 1) % 3)]};
}

double point_line_distance(const Vec2d& p, const Segment& s) {
  const double len = dist(s.a, s.b);
  if (len == 0) return dist(p, s.a);
  return std::abs((s.b[0] - s.a[0]) * (p[1] - s.a[1]) - (s.b[1] - s.a[1]) * (p[0] - s.a[0])) / len;
}

double nearest(const std::vector<Vec2d>& points, const Vec2d& p) {
  double best = std::numeric_limits<double>::infinity();
  for (const Vec2d& q : points) best = std::min(best, dist(p, q));
  return best;
}

/// Per face, per side k (corners k, k+1): the index of its edge, or kNone.
using SideEdges = std::vector<std::array<int, 3>>;

SideEdges sides_from_vertices(const Net& net) {
  SideEdges sides(net.corners.size(), {kNone, kNone, kNone});
  for (std::size_t e = 0; e < net.edges.size(); ++e) {
    const NetEdge& edge = net.edges[e];
    for (const std::uint32_t f : edge.faces) {
      const auto& v = net.face_vertices[f];
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t a = v[static_cast<std::size_t>(k)], b = v[static_cast<std::size_t>((k + 1) % 3)];
        if (std::min(a, b) == std::min(edge.vertices[0], edge.vertices[1]) &&
            std::max(a, b) == std::max(edge.vertices[0], edge.vertices[1]))
          sides[f][static_cast<std::size_t>(k)] = static_cast<int>(e);
      }
    }
  }
  return sides;
}

// Without face_vertices: a joined edge is the pair of sides of its two faces that coincide on the
// paper; a tab's edge is the side its base lies on; what is left is matched by length.
SideEdges sides_from_geometry(const Net& net, const std::vector<int>& tab_of_edge) {
  SideEdges sides(net.corners.size(), {kNone, kNone, kNone});
  const auto free_side = [&](std::uint32_t f, int k) { return sides[f][static_cast<std::size_t>(k)] == kNone; };
  for (std::size_t e = 0; e < net.edges.size(); ++e) {
    const NetEdge& edge = net.edges[e];
    const auto [f, g] = edge.faces;
    if (edge.kind == EdgeKind::cut || net.face_piece[f] != net.face_piece[g] || f == g) continue;
    double best = std::numeric_limits<double>::infinity();
    int bk = kNone, bl = kNone;
    for (int k = 0; k < 3; ++k)
      for (int l = 0; l < 3; ++l) {
        if (!free_side(f, k) || !free_side(g, l)) continue;
        const Segment s = side(net, f, k), t = side(net, g, l);
        const double d = std::min(dist(s.a, t.b) + dist(s.b, t.a), dist(s.a, t.a) + dist(s.b, t.b));
        if (d < best) best = d, bk = k, bl = l;
      }
    if (bk == kNone) continue;
    sides[f][static_cast<std::size_t>(bk)] = static_cast<int>(e);
    sides[g][static_cast<std::size_t>(bl)] = static_cast<int>(e);
  }
  for (std::size_t e = 0; e < net.edges.size(); ++e) {
    if (tab_of_edge[e] == kNone) continue;
    const Tab& tab = net.tabs[static_cast<std::size_t>(tab_of_edge[e])];
    double best = std::numeric_limits<double>::infinity();
    int bk = kNone;
    for (int k = 0; k < 3; ++k) {
      if (!free_side(tab.face, k)) continue;
      const Segment s = side(net, tab.face, k);
      const double d = nearest(tab.polygon, s.a) + nearest(tab.polygon, s.b);
      if (d < best) best = d, bk = k;
    }
    if (bk != kNone) sides[tab.face][static_cast<std::size_t>(bk)] = static_cast<int>(e);
  }
  // The rest: each face's unassigned edges to its unassigned sides, closest length to the edge's
  // side in its other face first.
  std::vector<std::vector<std::uint32_t>> open_edges(net.corners.size());
  for (std::size_t e = 0; e < net.edges.size(); ++e)
    for (const std::uint32_t f : net.edges[e].faces) {
      const auto& s = sides[f];
      if (std::find(s.begin(), s.end(), static_cast<int>(e)) == s.end())
        open_edges[f].push_back(static_cast<std::uint32_t>(e));
    }
  const auto length_elsewhere = [&](std::uint32_t e, std::uint32_t f) {
    for (const std::uint32_t g : net.edges[e].faces) {
      if (g == f) continue;
      for (int k = 0; k < 3; ++k)
        if (sides[g][static_cast<std::size_t>(k)] == static_cast<int>(e)) {
          const Segment s = side(net, g, k);
          return dist(s.a, s.b);
        }
    }
    return -1.0;
  };
  for (std::uint32_t f = 0; f < net.corners.size(); ++f) {
    for (const std::uint32_t e : open_edges[f]) {
      const double want = length_elsewhere(e, f);
      double best = std::numeric_limits<double>::infinity();
      int bk = kNone;
      for (int k = 0; k < 3; ++k) {
        if (!free_side(f, k)) continue;
        const Segment s = side(net, f, k);
        const double d = want < 0 ? 0 : std::abs(dist(s.a, s.b) - want);
        if (d < best) best = d, bk = k;
      }
      if (bk != kNone) sides[f][static_cast<std::size_t>(bk)] = static_cast<int>(e);
    }
  }
  return sides;
}

Vec2d centroid(const std::array<Vec2d, 3>& c) {
  return {(c[0][0] + c[1][0] + c[2][0]) / 3, (c[0][1] + c[1][1] + c[2][1]) / 3};
}

double area(const std::array<Vec2d, 3>& c) {
  return std::abs((c[1][0] - c[0][0]) * (c[2][1] - c[0][1]) - (c[1][1] - c[0][1]) * (c[2][0] - c[0][0])) / 2;
}

double inradius(const std::array<Vec2d, 3>& c) {
  const double perimeter = dist(c[0], c[1]) + dist(c[1], c[2]) + dist(c[2], c[0]);
  return perimeter > 0 ? 2 * area(c) / perimeter : 0;
}

std::string label_text(int label) { return std::to_string(label); }

// The mate's label: inside the face, just off the middle of its side, small enough for the face.
// Where a label goes: a point the side's own label is nearer to than to any other side, so a
// reader matching each label to its nearest cut side (the net checker does) finds the right one.

/// The unit normal of `s` pointing to the side of `towards`.
Vec2d normal_towards(const Segment& s, const Vec2d& towards) {
  const double len = dist(s.a, s.b);
  if (len == 0) return {0, 0};
  Vec2d n{-(s.b[1] - s.a[1]) / len, (s.b[0] - s.a[0]) / len};
  if ((towards[0] - s.a[0]) * n[0] + (towards[1] - s.a[1]) * n[1] < 0) n = {-n[0], -n[1]};
  return n;
}

// The mate's label: inside the face, straight in from the middle of its side. The middle of a
// side lies half the other sides' heights from them, so a quarter of the smaller height keeps it
// nearest its own side; a sixth of its own height keeps it clear of the face's centre.
TextMark mate_label(const Net& net, std::uint32_t f, const Segment& s, std::uint32_t e) {
  const auto& c = net.corners[f];
  const double len = dist(s.a, s.b);
  const double size = std::clamp(std::min(0.25 * len, 1.1 * inradius(c)), 1.0, 3.0);
  const double twice_area = 2 * area(c);
  double other_height = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < 3; ++k) {
    const Vec2d &a = c[k], &b = c[(k + 1) % 3];
    const bool own = dist(mid(a, b), mid(s.a, s.b)) <= 1e-9;
    if (!own && dist(a, b) > 0) other_height = std::min(other_height, twice_area / dist(a, b));
  }
  const double own_height = len > 0 ? twice_area / len : 0;
  const double offset = std::min({0.6 * size + 0.5, own_height / 6, 0.9 * other_height / 4});
  const Vec2d m = mid(s.a, s.b), n = normal_towards(s, centroid(c));
  return {{m[0] + n[0] * offset, m[1] + n[1] * offset}, label_text(net.edges[e].label), size, e};
}

double point_segment_distance(const Vec2d& p, const Segment& s) {
  const double vx = s.b[0] - s.a[0], vy = s.b[1] - s.a[1];
  const double len2 = vx * vx + vy * vy;
  const double t = len2 > 0 ? std::clamp(((p[0] - s.a[0]) * vx + (p[1] - s.a[1]) * vy) / len2, 0.0, 1.0) : 0.0;
  return dist(p, {s.a[0] + t * vx, s.a[1] + t * vy});
}

// The tab's label: on the tab, just out from the middle of the part of the edge the tab stands on
// (a tab may cover only part of its edge), less far out than the tab's own outline is from that
// point, so no face beyond the outline is nearer to the label than the tab's base.
TextMark tab_label(const Net& net, const Tab& tab, const Segment& base) {
  const double len = dist(base.a, base.b);
  const Vec2d dir = len > 0 ? Vec2d{(base.b[0] - base.a[0]) / len, (base.b[1] - base.a[1]) / len} : Vec2d{1, 0};
  const double eps = 1e-6 * std::max(1.0, len);
  Vec2d sum{0, 0};
  double height = 0, lo = len, hi = 0;
  int on_base = 0;
  for (const Vec2d& p : tab.polygon) {
    sum[0] += p[0], sum[1] += p[1];
    const double h = point_line_distance(p, base);
    height = std::max(height, h);
    if (h > eps) continue;
    const double t = (p[0] - base.a[0]) * dir[0] + (p[1] - base.a[1]) * dir[1];
    lo = std::min(lo, t), hi = std::max(hi, t), ++on_base;
  }
  if (on_base < 2) lo = 0, hi = len;
  const Vec2d m{base.a[0] + dir[0] * (lo + hi) / 2, base.a[1] + dir[1] * (lo + hi) / 2};
  double clearance = std::numeric_limits<double>::infinity();
  const std::size_t n = tab.polygon.size();
  for (std::size_t k = 0; k < n; ++k) {
    const Segment edge{tab.polygon[k], tab.polygon[(k + 1) % n]};
    if (point_line_distance(edge.a, base) <= eps && point_line_distance(edge.b, base) <= eps) continue;
    clearance = std::min(clearance, point_segment_distance(m, edge));
  }
  const double size = std::clamp(std::min(0.6 * height, 0.25 * (hi - lo)), 1.0, 3.0);
  const double offset = std::min({0.5 * size + 0.3, 0.4 * height, 0.45 * clearance});
  const double count = static_cast<double>(std::max<std::size_t>(n, 1));
  const Vec2d out = normal_towards(base, {sum[0] / count, sum[1] / count});
  return {{m[0] + out[0] * offset, m[1] + out[1] * offset}, label_text(net.edges[tab.edge].label), size, tab.edge};
}

}  // namespace

Result<PageDrawing> draw_page(const Net& net, int page) {
  if (page < 1 || page > net.pages)
    return fail(ErrorKind::invalid_input,
                fmt::format("page {} does not exist, the net has {} page(s)", page, net.pages));
  const std::size_t faces = net.corners.size();
  if (net.face_piece.size() != faces)
    return fail(fmt::format("the net has {} faces but {} face-to-piece entries", faces, net.face_piece.size()));
  for (const int p : net.face_piece)
    if (p < 0 || p >= static_cast<int>(net.pieces.size()))
      return fail(fmt::format("a face names piece index {}, the net has {} pieces", p, net.pieces.size()));
  if (!net.face_vertices.empty() && net.face_vertices.size() != faces)
    return fail(fmt::format("the net has {} faces but {} face_vertices entries", faces, net.face_vertices.size()));
  std::vector<int> tab_of_edge(net.edges.size(), kNone);
  for (std::size_t e = 0; e < net.edges.size(); ++e)
    for (const std::uint32_t f : net.edges[e].faces)
      if (f >= faces) return fail(fmt::format("edge {} names face {}, the net has {}", e, f, faces));
  for (std::size_t t = 0; t < net.tabs.size(); ++t) {
    const Tab& tab = net.tabs[t];
    if (tab.edge >= net.edges.size())
      return fail(fmt::format("tab {} names edge {}, the net has {}", t, tab.edge, net.edges.size()));
    const NetEdge& edge = net.edges[tab.edge];
    if (edge.kind != EdgeKind::cut) return fail(fmt::format("tab {} is on edge {}, which is a fold", t, tab.edge));
    if (tab.face != edge.faces[0] && tab.face != edge.faces[1])
      return fail(fmt::format("tab {} is on face {}, not one of edge {}'s faces", t, tab.face, tab.edge));
    if (tab.polygon.size() < 3) return fail(fmt::format("tab {} has {} corners", t, tab.polygon.size()));
    tab_of_edge[tab.edge] = static_cast<int>(t);
  }
  const auto on_page = [&](std::uint32_t f) {
    return net.pieces[static_cast<std::size_t>(net.face_piece[f])].page == page;
  };
  const SideEdges sides = net.face_vertices.empty() ? sides_from_geometry(net, tab_of_edge) : sides_from_vertices(net);
  const auto side_of = [&](std::uint32_t f, std::uint32_t e) -> std::optional<Segment> {
    for (int k = 0; k < 3; ++k)
      if (sides[f][static_cast<std::size_t>(k)] == static_cast<int>(e)) return side(net, f, k);
    return std::nullopt;
  };

  PageDrawing d;
  for (std::uint32_t e = 0; e < net.edges.size(); ++e) {
    const NetEdge& edge = net.edges[e];
    const auto [f, g] = edge.faces;
    if (edge.kind != EdgeKind::cut) {
      if (net.face_piece[f] != net.face_piece[g])
        return fail(fmt::format("edge {} is a fold between faces {} and {} of different pieces", e, f, g));
      if (!on_page(f) || edge.kind == EdgeKind::flat) continue;
      const auto s = side_of(f, e);
      if (!s) return fail(fmt::format("edge {} is not a side of face {}", e, f));
      (edge.kind == EdgeKind::mountain ? d.mountain : d.valley).push_back(*s);
      continue;
    }
    const Tab* tab = tab_of_edge[e] == kNone ? nullptr : &net.tabs[static_cast<std::size_t>(tab_of_edge[e])];
    for (const std::uint32_t face : {f, g}) {
      if (!on_page(face)) continue;
      const auto s = side_of(face, e);
      if (!s) return fail(fmt::format("edge {} is not a side of face {}", e, face));
      if (tab != nullptr && tab->face == face) {
        // The base is the fold the tab turns on; the rest of its outline is cut.
        d.mountain.push_back(*s);
        const std::size_t n = tab->polygon.size();
        const double eps = 1e-6 * std::max(1.0, dist(s->a, s->b));
        for (std::size_t k = 0; k < n; ++k) {
          const Segment t{tab->polygon[k], tab->polygon[(k + 1) % n]};
          const bool on_base = point_line_distance(t.a, *s) <= eps && point_line_distance(t.b, *s) <= eps;
          if (!on_base) d.cut.push_back(t);
        }
        d.tabs.push_back({static_cast<std::uint32_t>(tab_of_edge[e]), tab->polygon});
        d.edge_labels.push_back(tab_label(net, *tab, *s));
      } else {
        d.cut.push_back(*s);
        if (tab != nullptr) d.edge_labels.push_back(mate_label(net, face, *s, e));
      }
      if (face == g && f == g) break;
    }
  }
  for (std::size_t p = 0; p < net.pieces.size(); ++p) {
    const Piece& piece = net.pieces[p];
    if (piece.page != page || piece.faces.empty()) continue;
    std::uint32_t largest = piece.faces.front();
    for (const std::uint32_t f : piece.faces)
      if (area(net.corners[f]) > area(net.corners[largest])) largest = f;
    const double size = std::clamp(1.2 * inradius(net.corners[largest]), 2.0, 6.0);
    d.piece_numbers.push_back(
        {centroid(net.corners[largest]), "P" + std::to_string(piece.number), size, static_cast<std::uint32_t>(p)});
  }
  return d;
}

}  // namespace ae::papercraft
