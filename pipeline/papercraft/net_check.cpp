// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/papercraft/net_check.h"

#include <fmt/format.h>
#include <polyclipping/clipper.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <numeric>
#include <unordered_map>
#include <utility>

namespace ae::papercraft {
namespace {

constexpr std::size_t kMaxProblemLines = 200;
constexpr std::uint32_t kNone = 0xFFFFFFFFU;

// Problem lines, capped so that a wholly broken net still gives a readable report.
class Problems {
 public:
  explicit Problems(std::vector<std::string>& lines) : lines_(lines) {}
  void add(std::string line) {
    if (lines_.size() < kMaxProblemLines)
      lines_.push_back(std::move(line));
    else
      ++dropped_;
  }
  void finish() {
    if (dropped_ > 0) lines_.push_back(fmt::format("... and {} more problems", dropped_));
  }

 private:
  std::vector<std::string>& lines_;
  std::size_t dropped_ = 0;
};

double dist(const Vec2d& a, const Vec2d& b) { return std::hypot(a[0] - b[0], a[1] - b[1]); }

double dist3(const mesh::Vec3f& a, const mesh::Vec3f& b) {
  const double dx = double(a[0]) - b[0], dy = double(a[1]) - b[1], dz = double(a[2]) - b[2];
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

bool finite(const Vec2d& p) { return std::isfinite(p[0]) && std::isfinite(p[1]); }

// Distance from p to the segment a-b.
double segment_distance(const Vec2d& p, const Vec2d& a, const Vec2d& b) {
  const double vx = b[0] - a[0], vy = b[1] - a[1];
  const double len2 = vx * vx + vy * vy;
  double t = len2 > 0 ? ((p[0] - a[0]) * vx + (p[1] - a[1]) * vy) / len2 : 0;
  t = std::clamp(t, 0.0, 1.0);
  return dist(p, {a[0] + t * vx, a[1] + t * vy});
}

double cross(const Vec2d& a, const Vec2d& b, const Vec2d& c) {
  return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
}

std::uint64_t edge_key(std::uint32_t a, std::uint32_t b) {
  if (a > b) std::swap(a, b);
  return (std::uint64_t{a} << 32) | b;
}

struct Side {
  std::uint32_t face = 0;
  int k = 0;  // corner k to corner k+1
};

// The paper mesh's edges: each with the face sides on it (two on a closed manifold mesh).
struct PaperEdges {
  std::unordered_map<std::uint64_t, std::vector<Side>> sides;
  std::vector<std::array<std::uint32_t, 3>> neighbour;  // per face side: the face across it, or kNone
};

PaperEdges paper_edges(const mesh::TriMesh& paper) {
  PaperEdges e;
  const auto& t = paper.triangles;
  for (std::uint32_t f = 0; f < t.size(); ++f)
    for (int k = 0; k < 3; ++k) e.sides[edge_key(t[f][k], t[f][(k + 1) % 3])].push_back({f, k});
  e.neighbour.assign(t.size(), {kNone, kNone, kNone});
  for (const auto& [key, sides] : e.sides)
    if (sides.size() == 2) {
      e.neighbour[sides[0].face][sides[0].k] = sides[1].face;
      e.neighbour[sides[1].face][sides[1].k] = sides[0].face;
    }
  return e;
}

std::string edge_name(const mesh::TriMesh& paper, const Side& s) {
  const auto& t = paper.triangles[s.face];
  const std::uint32_t a = t[s.k], b = t[(s.k + 1) % 3];
  return fmt::format("edge {}-{}", std::min(a, b), std::max(a, b));
}

// Points of one page within kSamePointMm of each other become one point id (grid hashing).
class PointIds {
 public:
  int id(int page, const Vec2d& p) {
    const auto cx = static_cast<std::int64_t>(std::floor(p[0] / kSamePointMm));
    const auto cy = static_cast<std::int64_t>(std::floor(p[1] / kSamePointMm));
    for (std::int64_t dx = -1; dx <= 1; ++dx)
      for (std::int64_t dy = -1; dy <= 1; ++dy) {
        auto it = cells_.find(key(page, cx + dx, cy + dy));
        if (it == cells_.end()) continue;
        for (int i : it->second)
          if (dist(points_[i], p) <= kSamePointMm) return i;
      }
    points_.push_back(p);
    const int i = static_cast<int>(points_.size() - 1);
    cells_[key(page, cx, cy)].push_back(i);
    return i;
  }

 private:
  // Page and cell packed into one word: pages below 2^12, cells within ±2^25 (33 m at 1 µm);
  // beyond, cells alias, which costs only a distance test.
  static std::uint64_t key(int page, std::int64_t x, std::int64_t y) {
    const auto u = [](std::int64_t v) { return static_cast<std::uint64_t>(v + (std::int64_t{1} << 25)) & 0x3FFFFFFU; };
    return (static_cast<std::uint64_t>(page & 0xFFF) << 52) | (u(x) << 26) | u(y);
  }
  std::unordered_map<std::uint64_t, std::vector<int>> cells_;
  std::vector<Vec2d> points_;
};

struct UnionFind {
  std::vector<std::uint32_t> parent;
  explicit UnionFind(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0U); }
  std::uint32_t find(std::uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  void unite(std::uint32_t a, std::uint32_t b) { parent[find(a)] = find(b); }
};

// One outline on a page for the overlap check.
struct Outline {
  ClipperLib::Path path;
  double perimeter_mm = 0;
  std::string name;
  bool tab = false;
  ClipperLib::cInt min_x = 0, max_x = 0, min_y = 0, max_y = 0;
};

Outline outline(const std::vector<Vec2d>& points, std::string name, bool tab) {
  Outline o;
  o.name = std::move(name);
  o.tab = tab;
  for (std::size_t i = 0; i < points.size(); ++i) {
    o.path.push_back({static_cast<ClipperLib::cInt>(std::llround(points[i][0] / kGridMm)),
                      static_cast<ClipperLib::cInt>(std::llround(points[i][1] / kGridMm))});
    o.perimeter_mm += dist(points[i], points[(i + 1) % points.size()]);
  }
  if (!ClipperLib::Orientation(o.path)) ClipperLib::ReversePath(o.path);
  o.min_x = o.max_x = o.path[0].X;
  o.min_y = o.max_y = o.path[0].Y;
  for (const auto& p : o.path) {
    o.min_x = std::min(o.min_x, p.X), o.max_x = std::max(o.max_x, p.X);
    o.min_y = std::min(o.min_y, p.Y), o.max_y = std::max(o.max_y, p.Y);
  }
  return o;
}

double area_mm2(const ClipperLib::Paths& paths) {
  double a = 0;
  for (const auto& p : paths) a += ClipperLib::Area(p);
  return a * kGridMm * kGridMm;
}

double intersection_mm2(const Outline& a, const Outline& b) {
  ClipperLib::Clipper c;
  c.AddPath(a.path, ClipperLib::ptSubject, true);
  c.AddPath(b.path, ClipperLib::ptClip, true);
  ClipperLib::Paths out;
  c.Execute(ClipperLib::ctIntersection, out, ClipperLib::pftNonZero, ClipperLib::pftNonZero);
  return area_mm2(out);
}

// Overlap of one page's outlines: Σ areas − area of the union; when above the snapping bound, the
// overlapping pairs are named (sweep over x, exact pairwise intersection).
void check_page_overlap(int page, std::vector<Outline>& outlines, NetCheck& check, Problems& problems,
                        std::vector<bool>& tab_collides, const std::vector<int>& tab_index) {
  if (outlines.empty()) return;
  ClipperLib::Paths all;
  double sum = 0, perimeter = 0;
  for (const Outline& o : outlines) {
    all.push_back(o.path);
    sum += ClipperLib::Area(o.path) * kGridMm * kGridMm;
    perimeter += o.perimeter_mm;
  }
  ClipperLib::Clipper c;
  c.AddPaths(all, ClipperLib::ptSubject, true);
  ClipperLib::Paths united;
  c.Execute(ClipperLib::ctUnion, united, ClipperLib::pftNonZero, ClipperLib::pftNonZero);
  const double overlap = std::max(0.0, sum - area_mm2(united));
  const double tolerance = perimeter * kGridMm;
  check.overlap_area_mm2 += overlap;
  check.overlap_tolerance_mm2 += tolerance;
  if (overlap <= tolerance) return;

  std::vector<std::size_t> order(outlines.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return outlines[a].min_x < outlines[b].min_x; });
  int pairs = 0;
  for (std::size_t i = 0; i < order.size(); ++i) {
    const Outline& a = outlines[order[i]];
    for (std::size_t j = i + 1; j < order.size() && outlines[order[j]].min_x < a.max_x; ++j) {
      const Outline& b = outlines[order[j]];
      if (b.max_y <= a.min_y || b.min_y >= a.max_y) continue;
      const double area = intersection_mm2(a, b);
      if (area <= (a.perimeter_mm + b.perimeter_mm) * kGridMm) continue;
      ++pairs;
      problems.add(fmt::format("page {}: {} and {} overlap by {:.4g} mm²", page, a.name, b.name, area));
      for (std::size_t idx : {order[i], order[j]})
        if (tab_index[idx] >= 0) tab_collides[static_cast<std::size_t>(tab_index[idx])] = true;
    }
  }
  if (pairs == 0)
    problems.add(
        fmt::format("page {}: faces and tabs overlap by {:.4g} mm² in all (more than the {:.2g} mm² snapping "
                    "bound)",
                    page, overlap, tolerance));
}

}  // namespace

NetMarks marks_of(const mesh::TriMesh& paper, const Net& net) {
  NetMarks marks;
  std::unordered_map<std::uint64_t, int> label;
  for (const NetEdge& e : net.edges)
    if (e.kind == EdgeKind::cut) label[edge_key(e.vertices[0], e.vertices[1])] = e.label;
  marks.side_labels.assign(paper.triangles.size(), {0, 0, 0});
  for (std::size_t f = 0; f < paper.triangles.size(); ++f)
    for (int k = 0; k < 3; ++k) {
      auto it = label.find(edge_key(paper.triangles[f][k], paper.triangles[f][(k + 1) % 3]));
      if (it != label.end()) marks.side_labels[f][k] = it->second;
    }
  for (const Tab& t : net.tabs) {
    int page = 0;
    if (t.face < net.face_piece.size()) {
      const int piece = net.face_piece[t.face];
      if (piece >= 0 && static_cast<std::size_t>(piece) < net.pieces.size()) page = net.pieces[piece].page;
    }
    marks.tab_pages.push_back(page);
  }
  return marks;
}

NetCheck check_net(const mesh::TriMesh& paper, const Net& net) { return check_net(paper, net, marks_of(paper, net)); }

NetCheck check_net(const mesh::TriMesh& paper, const Net& net, const NetMarks& marks) {
  NetCheck check;
  Problems problems(check.problems);
  const std::size_t faces = paper.triangles.size();
  check.faces = static_cast<int>(net.corners.size());
  check.pieces = static_cast<int>(net.pieces.size());
  check.pages = net.pages;
  check.tabs = static_cast<int>(net.tabs.size());
  const auto done = [&] {
    problems.finish();
    return check;
  };
  // --- Shape of the value: everything below indexes by face.
  if (faces == 0) {
    problems.add("the paper mesh has no faces");
    return done();
  }
  for (const auto& t : paper.triangles)
    for (std::uint32_t v : t)
      if (v >= paper.positions.size()) {
        problems.add(fmt::format("the paper mesh refers to vertex {} of {}", v, paper.positions.size()));
        return done();
      }
  if (net.corners.size() != faces || net.face_piece.size() != faces || marks.side_labels.size() != faces ||
      marks.tab_pages.size() != net.tabs.size()) {
    problems.add(fmt::format("the net has {} faces ({} with a piece) but the paper mesh has {}", net.corners.size(),
                             net.face_piece.size(), faces));
    return done();
  }
  if (net.pages < 1) problems.add(fmt::format("the net has {} pages", net.pages));
  std::vector<int> page_of(faces, 0);
  std::vector<int> listed(faces, 0);
  for (std::size_t p = 0; p < net.pieces.size(); ++p) {
    const Piece& piece = net.pieces[p];
    if (piece.page < 1 || piece.page > net.pages)
      problems.add(
          fmt::format("piece {} is on page {}, the net has pages 1 to {}", piece.number, piece.page, net.pages));
    for (std::uint32_t f : piece.faces) {
      if (f >= faces) {
        problems.add(fmt::format("piece {} lists face {} of {}", piece.number, f, faces));
        continue;
      }
      ++listed[f];
      if (net.face_piece[f] != static_cast<int>(p))
        problems.add(fmt::format("face {} is listed in piece {} but belongs to piece index {}", f, piece.number,
                                 net.face_piece[f]));
    }
  }
  for (std::size_t f = 0; f < faces; ++f) {
    const int p = net.face_piece[f];
    if (p < 0 || static_cast<std::size_t>(p) >= net.pieces.size()) {
      problems.add(fmt::format("face {} belongs to no piece (index {})", f, p));
      continue;
    }
    if (listed[f] != 1) problems.add(fmt::format("face {} is listed in {} pieces", f, listed[f]));
    page_of[f] = net.pieces[p].page;
  }

  // --- Congruence and orientation, face by face.
  std::vector<bool> usable(faces, true);
  for (std::size_t f = 0; f < faces; ++f) {
    const auto& c = net.corners[f];
    const auto& t = paper.triangles[f];
    if (!finite(c[0]) || !finite(c[1]) || !finite(c[2])) {
      problems.add(fmt::format("face {} on page {} has a corner that is not a finite number", f, page_of[f]));
      usable[f] = false;
      check.max_edge_length_error = std::max(check.max_edge_length_error, 1.0);
      continue;
    }
    for (int k = 0; k < 3; ++k) {
      const double l3 = dist3(paper.positions[t[k]], paper.positions[t[(k + 1) % 3]]);
      const double l2 = dist(c[k], c[(k + 1) % 3]);
      const double err = l3 > 0 ? std::abs(l2 - l3) / l3 : (l2 > 0 ? 1.0 : 0.0);
      check.max_edge_length_error = std::max(check.max_edge_length_error, err);
      if (err > kMaxEdgeLengthError)
        problems.add(
            fmt::format("face {} on page {}: {} is {:.4f} mm on the page but {:.4f} mm in paper.obj ({:.3f} %)", f,
                        page_of[f], edge_name(paper, {static_cast<std::uint32_t>(f), k}), l2, l3, err * 100));
    }
    // Printed side out: counter-clockwise to a reader, so negative shoelace in y-down coordinates.
    if (cross(c[0], c[1], c[2]) >= 0)
      problems.add(
          fmt::format("face {} on page {} is mirrored (its corners run clockwise on the page)", f, page_of[f]));
  }

  // --- The net's edges against the paper's.
  const PaperEdges pe = paper_edges(paper);
  std::unordered_map<std::uint64_t, const NetEdge*> net_edge;
  for (const NetEdge& e : net.edges) {
    const std::uint64_t key = edge_key(e.vertices[0], e.vertices[1]);
    if (pe.sides.count(key) == 0)
      problems.add(fmt::format("the net lists edge {}-{}, which is not an edge of the paper mesh", e.vertices[0],
                               e.vertices[1]));
    else if (!net_edge.emplace(key, &e).second)
      problems.add(fmt::format("the net lists edge {}-{} twice", e.vertices[0], e.vertices[1]));
    if (e.kind == EdgeKind::cut) ++check.cut_edges;
  }
  for (const auto& [key, sides] : pe.sides) {
    if (sides.size() != 2)
      problems.add(fmt::format("{} of the paper mesh has {} faces (a closed mesh has 2)", edge_name(paper, sides[0]),
                               sides.size()));
    if (net_edge.count(key) == 0) problems.add(fmt::format("the net does not list {}", edge_name(paper, sides[0])));
  }
  const auto kind_of = [&](const Side& s) {
    const auto& t = paper.triangles[s.face];
    auto it = net_edge.find(edge_key(t[s.k], t[(s.k + 1) % 3]));
    return it == net_edge.end() ? EdgeKind::cut : it->second->kind;
  };

  // --- Joins on the page: sides with the same two points, on the same page.
  PointIds ids;
  std::vector<std::array<int, 3>> point(faces, {-1, -1, -1});
  for (std::size_t f = 0; f < faces; ++f)
    if (usable[f])
      for (int k = 0; k < 3; ++k) point[f][k] = ids.id(page_of[f], net.corners[f][k]);
  std::map<std::pair<int, int>, std::vector<Side>> sides_2d;
  for (std::uint32_t f = 0; f < faces; ++f)
    if (usable[f])
      for (int k = 0; k < 3; ++k) sides_2d[std::minmax(point[f][k], point[f][(k + 1) % 3])].push_back({f, k});
  std::vector<std::array<Side, 3>> joined(faces);  // partner side on the page; face = kNone when none
  for (auto& j : joined) j.fill({kNone, 0});
  for (const auto& [key, list] : sides_2d) {
    if (list.size() > 2) {
      problems.add(fmt::format("page {}: {} faces share one edge on the page (faces {}, {}, {}, ...)",
                               page_of[list[0].face], list.size(), list[0].face, list[1].face, list[2].face));
      continue;
    }
    if (list.size() != 2) continue;
    const Side a = list[0], b = list[1];
    const auto& ta = paper.triangles[a.face];
    const auto& tb = paper.triangles[b.face];
    // Joined properly: b runs the other way over the same 3D vertices.
    const bool same_3d = ta[a.k] == tb[(b.k + 1) % 3] && ta[(a.k + 1) % 3] == tb[b.k] &&
                         point[a.face][a.k] == point[b.face][(b.k + 1) % 3];
    if (!same_3d) {
      problems.add(
          fmt::format("page {}: faces {} and {} are joined on the page along their {} and {}, which are not "
                      "one edge of the paper mesh",
                      page_of[a.face], a.face, b.face, edge_name(paper, a), edge_name(paper, b)));
      continue;
    }
    joined[a.face][a.k] = b;
    joined[b.face][b.k] = a;
    if (kind_of(a) == EdgeKind::cut)
      problems.add(
          fmt::format("page {}: faces {} and {} are joined on the page across {}, which the net marks as a cut",
                      page_of[a.face], a.face, b.face, edge_name(paper, a)));
  }
  for (const NetEdge& e : net.edges) {
    if (e.kind == EdgeKind::cut) continue;
    auto it = pe.sides.find(edge_key(e.vertices[0], e.vertices[1]));
    if (it == pe.sides.end() || it->second.size() != 2) continue;
    const Side a = it->second[0];
    if (joined[a.face][a.k].face != it->second[1].face)
      problems.add(fmt::format(
          "edge {}-{} is a fold, but faces {} (page {}) and {} (page {}) are not joined there on "
          "the page",
          e.vertices[0], e.vertices[1], a.face, page_of[a.face], it->second[1].face, page_of[it->second[1].face]));
  }

  // --- Tabs: one per cut edge, on the face's side of the cut, pointing away from the face.
  std::unordered_map<std::uint64_t, int> tabs_on;
  for (std::size_t i = 0; i < net.tabs.size(); ++i) {
    const Tab& tab = net.tabs[i];
    const std::string where = fmt::format("tab {} (page {})", i, marks.tab_pages[i]);
    bool ok = tab.polygon.size() >= 3;
    for (const Vec2d& p : tab.polygon) ok = ok && finite(p);
    if (!ok) {
      problems.add(where + " is not a polygon of finite points");
      continue;
    }
    if (tab.edge >= net.edges.size() || tab.face >= faces) {
      problems.add(where + " lies on no cut edge of its page");
      continue;
    }
    const NetEdge& e = net.edges[tab.edge];
    const auto& t = paper.triangles[tab.face];
    int k = -1;
    for (int s = 0; s < 3; ++s)
      if (edge_key(t[s], t[(s + 1) % 3]) == edge_key(e.vertices[0], e.vertices[1])) k = s;
    if (k < 0) {
      problems.add(fmt::format("{} is on edge {}-{} but on face {}, which does not have that edge", where,
                               e.vertices[0], e.vertices[1], tab.face));
      continue;
    }
    if (e.kind != EdgeKind::cut) {
      problems.add(fmt::format("{} is on edge {}-{}, which is a fold, not a cut", where, e.vertices[0], e.vertices[1]));
      continue;
    }
    ++tabs_on[edge_key(e.vertices[0], e.vertices[1])];
    if (!usable[tab.face] || marks.tab_pages[i] != page_of[tab.face]) {
      if (usable[tab.face])
        problems.add(fmt::format("{} of face {} is on page {}, its face on page {}", where, tab.face,
                                 marks.tab_pages[i], page_of[tab.face]));
      continue;
    }
    const Vec2d a = net.corners[tab.face][k], b = net.corners[tab.face][(k + 1) % 3];
    const Vec2d opposite = net.corners[tab.face][(k + 2) % 3];
    int on_base = 0;
    Vec2d centroid{0, 0};
    for (const Vec2d& p : tab.polygon) {
      if (segment_distance(p, a, b) <= kSamePointMm) ++on_base;
      centroid = {centroid[0] + p[0] / tab.polygon.size(), centroid[1] + p[1] / tab.polygon.size()};
    }
    if (on_base < 2)
      problems.add(
          fmt::format("{} of face {} does not stand on its {}", where, tab.face, edge_name(paper, {tab.face, k})));
    else if (cross(a, b, centroid) * cross(a, b, opposite) >= 0)
      problems.add(fmt::format("{} of face {} lies over its own face instead of beyond its {}", where, tab.face,
                               edge_name(paper, {tab.face, k})));
  }
  for (const NetEdge& e : net.edges) {
    if (e.kind != EdgeKind::cut) continue;
    const int n = tabs_on[edge_key(e.vertices[0], e.vertices[1])];
    if (n == 0) {
      ++check.missing_tabs;
      problems.add(fmt::format("cut edge {}-{} (faces {} and {}) has no tab", e.vertices[0], e.vertices[1], e.faces[0],
                               e.faces[1]));
    } else if (n > 1) {
      check.double_tabs += n - 1;
      problems.add(fmt::format("cut edge {}-{} (faces {} and {}) has {} tabs", e.vertices[0], e.vertices[1], e.faces[0],
                               e.faces[1], n));
    }
  }

  // --- Labels: the same number beside both mates of each cut edge, a different one for each edge.
  std::map<int, std::vector<Side>> label_sides;
  for (std::uint32_t f = 0; f < faces; ++f)
    for (int k = 0; k < 3; ++k)
      if (marks.side_labels[f][k] != 0 && kind_of({f, k}) == EdgeKind::cut)
        label_sides[marks.side_labels[f][k]].push_back({f, k});
  for (const auto& [key, sides] : pe.sides) {
    if (sides.size() != 2 || kind_of(sides[0]) != EdgeKind::cut) continue;
    const int la = marks.side_labels[sides[0].face][sides[0].k], lb = marks.side_labels[sides[1].face][sides[1].k];
    if (la == 0 || lb == 0 || la != lb) {
      ++check.label_mismatches;
      problems.add(fmt::format("cut {}: label {} beside face {} (page {}) but {} beside face {} (page {})",
                               edge_name(paper, sides[0]), la == 0 ? "none" : std::to_string(la), sides[0].face,
                               page_of[sides[0].face], lb == 0 ? "none" : std::to_string(lb), sides[1].face,
                               page_of[sides[1].face]));
    }
  }
  for (const auto& [label, sides] : label_sides)
    if (sides.size() > 2) {
      ++check.label_mismatches;
      problems.add(
          fmt::format("label {} is printed beside {} edges (faces {}, {}, {}, ...); a label names one cut edge", label,
                      sides.size(), sides[0].face, sides[1].face, sides[2].face));
    }

  // --- Margins.
  const Sheet& sheet = net.sheet;
  const auto inside = [&](const Vec2d& p) {
    return p[0] >= sheet.margin_mm - kMarginSlackMm && p[0] <= sheet.width_mm - sheet.margin_mm + kMarginSlackMm &&
           p[1] >= sheet.margin_mm - kMarginSlackMm && p[1] <= sheet.height_mm - sheet.margin_mm + kMarginSlackMm;
  };
  const std::string printable =
      fmt::format("{:.1f}..{:.1f} x {:.1f}..{:.1f} mm", sheet.margin_mm, sheet.width_mm - sheet.margin_mm,
                  sheet.margin_mm, sheet.height_mm - sheet.margin_mm);
  for (std::size_t f = 0; f < faces; ++f) {
    if (!usable[f]) continue;
    const auto& c = net.corners[f];
    for (const Vec2d& p : c)
      if (!inside(p)) {
        ++check.outside_page;
        problems.add(fmt::format("face {} on page {} reaches ({:.2f}, {:.2f}) mm, outside the printable {} of {}", f,
                                 page_of[f], p[0], p[1], printable, sheet.name));
        break;
      }
  }
  for (std::size_t i = 0; i < net.tabs.size(); ++i)
    for (const Vec2d& p : net.tabs[i].polygon)
      if (finite(p) && !inside(p)) {
        ++check.outside_page;
        problems.add(fmt::format("tab {} on page {} reaches ({:.2f}, {:.2f}) mm, outside the printable {} of {}", i,
                                 marks.tab_pages[i], p[0], p[1], printable, sheet.name));
        break;
      }

  // --- Overlap, page by page.
  std::map<int, std::vector<Outline>> outlines;
  std::map<int, std::vector<int>> tab_index;
  for (std::size_t f = 0; f < faces; ++f) {
    if (!usable[f]) continue;
    const auto& c = net.corners[f];
    if (cross(c[0], c[1], c[2]) == 0) continue;
    outlines[page_of[f]].push_back(outline({c[0], c[1], c[2]}, fmt::format("face {}", f), false));
    tab_index[page_of[f]].push_back(-1);
  }
  for (std::size_t i = 0; i < net.tabs.size(); ++i) {
    const Tab& tab = net.tabs[i];
    if (tab.polygon.size() < 3 || !std::all_of(tab.polygon.begin(), tab.polygon.end(), finite)) continue;
    Outline o = outline(tab.polygon, fmt::format("tab {} (of face {})", i, tab.face), true);
    if (ClipperLib::Area(o.path) == 0) continue;
    outlines[marks.tab_pages[i]].push_back(std::move(o));
    tab_index[marks.tab_pages[i]].push_back(static_cast<int>(i));
  }
  std::vector<bool> tab_collides(net.tabs.size(), false);
  for (auto& [page, list] : outlines) check_page_overlap(page, list, check, problems, tab_collides, tab_index[page]);
  check.tab_collisions = static_cast<int>(std::count(tab_collides.begin(), tab_collides.end(), true));

  // --- Glue: join the corners the page joins and those the labels pair; the paper must come back.
  UnionFind glue(3 * faces);
  const auto corner = [](std::uint32_t f, int k) { return static_cast<std::uint32_t>(3 * f + (k % 3)); };
  std::vector<std::array<std::uint32_t, 3>> partner(faces, {kNone, kNone, kNone});
  for (std::uint32_t f = 0; f < faces; ++f)
    for (int k = 0; k < 3; ++k)
      if (const Side s = joined[f][k]; s.face != kNone) {
        glue.unite(corner(f, k), corner(s.face, s.k + 1));
        partner[f][k] = s.face;
      }
  for (const auto& [label, sides] : label_sides) {
    if (sides.size() != 2) continue;
    const Side a = sides[0], b = sides[1];
    glue.unite(corner(a.face, a.k), corner(b.face, b.k + 1));
    glue.unite(corner(a.face, a.k + 1), corner(b.face, b.k));
    partner[a.face][a.k] = b.face;
    partner[b.face][b.k] = a.face;
  }
  bool restored = true;
  int unglued = 0, misglued = 0;
  for (std::uint32_t f = 0; f < faces; ++f)
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t want = pe.neighbour[f][k], got = partner[f][k];
      if (got == want && got != kNone) continue;
      restored = false;
      if (got == kNone) {
        if (++unglued <= 5)
          problems.add(
              fmt::format("gluing: {} of face {} (page {}) is glued to nothing (no join on the page, no label "
                          "mate)",
                          edge_name(paper, {f, k}), f, page_of[f]));
      } else if (++misglued <= 5) {
        problems.add(
            fmt::format("gluing: {} of face {} (page {}) is glued to face {}, but in the paper mesh face {} "
                        "is across it",
                        edge_name(paper, {f, k}), f, page_of[f], got, want));
      }
    }
  if (unglued > 5 || misglued > 5)
    problems.add(
        fmt::format("gluing: {} face sides glued to nothing and {} to the wrong face in all", unglued, misglued));
  // Each glued corner class must be one paper vertex, and each paper vertex one class.
  std::unordered_map<std::uint32_t, std::uint32_t> vertex_of_class;
  std::vector<std::vector<std::uint32_t>> classes_of_vertex(paper.positions.size());
  int merged = 0, split = 0;
  std::vector<bool> used(paper.positions.size(), false);
  for (std::uint32_t f = 0; f < faces; ++f)
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t cls = glue.find(corner(f, k)), v = paper.triangles[f][k];
      used[v] = true;
      auto [it, fresh] = vertex_of_class.emplace(cls, v);
      if (!fresh && it->second != v && ++merged <= 3)
        problems.add(fmt::format("gluing: paper vertices {} and {} end up as one point (at face {} corner {})",
                                 it->second, v, f, k));
      auto& list = classes_of_vertex[v];
      if (std::find(list.begin(), list.end(), cls) == list.end()) list.push_back(cls);
    }
  for (std::size_t v = 0; v < classes_of_vertex.size(); ++v)
    if (classes_of_vertex[v].size() > 1 && ++split <= 3)
      problems.add(fmt::format("gluing: paper vertex {} ends up in {} places", v, classes_of_vertex[v].size()));
  const auto used_vertices = static_cast<std::size_t>(std::count(used.begin(), used.end(), true));
  if (vertex_of_class.size() != used_vertices) {
    restored = false;
    problems.add(fmt::format("gluing gives {} vertices, the paper mesh has {}", vertex_of_class.size(), used_vertices));
  }
  if (merged > 0 || split > 0) restored = false;
  check.topology_restored = restored;
  return done();
}

}  // namespace ae::papercraft
