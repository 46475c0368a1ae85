// SPDX-License-Identifier: GPL-2.0-or-later
// Max-rects packing (Jukka Jylänki, "A thousand ways to pack the bin", 2010): each page keeps the
// maximal free rectangles; a box goes where its shorter leftover side is smallest. Boxes are
// placed largest first over all pages opened so far, a new page only when none takes it.
#include "pipeline/papercraft/pack.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <optional>

#include <fmt/format.h>

#include "pipeline/papercraft/overlap_2d.h"  // convex_hull: the unfolder's, one hull in the tree

namespace ae::papercraft {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kFitSlackMm = 1e-9;

Vec2d rotated(const Vec2d& p, double c, double s) { return {c * p[0] - s * p[1], s * p[0] + c * p[1]}; }

struct Box {
  double angle = 0;  // rotate the piece by this (radians, counter-clockwise in its frame)
  double w = 0, h = 0;
};

Box box_at(const std::vector<Vec2d>& hull, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  for (const Vec2d& p : hull) {
    const Vec2d q = rotated(p, c, s);
    x0 = std::min(x0, q[0]), x1 = std::max(x1, q[0]);
    y0 = std::min(y0, q[1]), y1 = std::max(y1, q[1]);
  }
  return {angle, x1 - x0, y1 - y0};
}

bool fits(double w, double h, double width, double height) {
  return (w <= width + kFitSlackMm && h <= height + kFitSlackMm) ||
         (h <= width + kFitSlackMm && w <= height + kFitSlackMm);
}

/// The smallest-area box among the hull's edge directions that fits the printable area; when none
/// of those fits (a long thin piece on the diagonal), whole degrees are tried too.
std::optional<Box> best_box(const std::vector<Vec2d>& hull, double width, double height, Box& smallest) {
  std::vector<double> angles;
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const Vec2d& a = hull[i];
    const Vec2d& b = hull[(i + 1) % hull.size()];
    angles.push_back(-std::atan2(b[1] - a[1], b[0] - a[0]));
  }
  if (angles.empty()) angles.push_back(0);
  std::optional<Box> best;
  smallest = box_at(hull, angles.front());
  for (const double a : angles) {
    const Box b = box_at(hull, a);
    if (b.w * b.h < smallest.w * smallest.h) smallest = b;
    if (fits(b.w, b.h, width, height) && (!best || b.w * b.h < best->w * best->h)) best = b;
  }
  if (best) return best;
  for (int deg = 0; deg < 180; ++deg) {
    const Box b = box_at(hull, deg * kPi / 180);
    if (fits(b.w, b.h, width, height) && (!best || b.w * b.h < best->w * best->h)) best = b;
  }
  return best;
}

struct Rect {
  double x = 0, y = 0, w = 0, h = 0;
};

bool contains(const Rect& outer, const Rect& inner) {
  return inner.x >= outer.x && inner.y >= outer.y && inner.x + inner.w <= outer.x + outer.w &&
         inner.y + inner.h <= outer.y + outer.h;
}

struct Spot {
  Rect rect;
  double score = 0;   // the shorter leftover side
  bool turn = false;  // the box turned a quarter
};

class MaxRectsPage {
 public:
  MaxRectsPage(double w, double h) : free_{{0, 0, w, h}} {}

  /// Best short side fit of a w x h box, turned or not; score lower is better.
  [[nodiscard]] std::optional<Spot> find(double w, double h) const {
    std::optional<Spot> best;
    for (const Rect& f : free_) {
      for (const bool turn : {false, true}) {
        const double bw = turn ? h : w, bh = turn ? w : h;
        if (bw > f.w + kFitSlackMm || bh > f.h + kFitSlackMm) continue;
        const double score = std::min(f.w - bw, f.h - bh);
        if (!best || score < best->score) best = Spot{{f.x, f.y, bw, bh}, score, turn};
      }
    }
    return best;
  }

  void place(const Rect& r) {
    std::vector<Rect> next;
    for (const Rect& f : free_) {
      const bool apart = r.x >= f.x + f.w || r.x + r.w <= f.x || r.y >= f.y + f.h || r.y + r.h <= f.y;
      if (apart) {
        next.push_back(f);
        continue;
      }
      if (r.x > f.x) next.push_back({f.x, f.y, r.x - f.x, f.h});
      if (r.x + r.w < f.x + f.w) next.push_back({r.x + r.w, f.y, f.x + f.w - (r.x + r.w), f.h});
      if (r.y > f.y) next.push_back({f.x, f.y, f.w, r.y - f.y});
      if (r.y + r.h < f.y + f.h) next.push_back({f.x, r.y + r.h, f.w, f.y + f.h - (r.y + r.h)});
    }
    free_.clear();
    for (std::size_t i = 0; i < next.size(); ++i) {
      bool redundant = false;
      for (std::size_t j = 0; j < next.size() && !redundant; ++j) {
        if (i == j || !contains(next[j], next[i])) continue;
        // Of two equal rectangles keep the first.
        redundant = !contains(next[i], next[j]) || j < i;
      }
      if (!redundant) free_.push_back(next[i]);
    }
  }

 private:
  std::vector<Rect> free_;
};

void transform_piece(Net& net, int piece, double angle, bool turn, double x, double y) {
  double c = std::cos(angle), s = std::sin(angle);
  if (turn) {  // a further quarter turn: (c, s) of angle + 90°
    const double c2 = -s, s2 = c;
    c = c2, s = s2;
  }
  const std::vector<Vec2d> points = piece_points(net, piece);
  double x0 = 1e300, y0 = 1e300;
  for (const Vec2d& p : points) {
    const Vec2d q = rotated(p, c, s);
    x0 = std::min(x0, q[0]), y0 = std::min(y0, q[1]);
  }
  const auto move = [&](Vec2d& p) {
    const Vec2d q = rotated(p, c, s);
    p = {q[0] - x0 + x, q[1] - y0 + y};
  };
  for (const std::uint32_t f : net.pieces[static_cast<std::size_t>(piece)].faces)
    for (Vec2d& p : net.corners[f]) move(p);
  for (Tab& tab : net.tabs)
    if (net.face_piece[tab.face] == piece)
      for (Vec2d& p : tab.polygon) move(p);
}

struct Placement {
  int page = 0;  // 1-based
  Spot spot;
};

struct Plan {
  int pages = 0;
  std::vector<Placement> placements;  // per piece
};

/// Boxes in `order` onto pages of width x height. The gap is added to every box and to the page,
/// so it lies only between boxes. Every box fits an empty page (best_box chose it so).
Plan plan_pages(const std::vector<Box>& boxes, const std::vector<int>& order, double width, double height) {
  Plan plan;
  plan.placements.resize(boxes.size());
  std::vector<MaxRectsPage> pages;
  for (const int i : order) {
    const Box& b = boxes[static_cast<std::size_t>(i)];
    const double w = b.w + kPieceGapMm, h = b.h + kPieceGapMm;
    std::size_t page = 0;
    std::optional<Spot> spot;
    for (; page < pages.size() && !spot; ++page) spot = pages[page].find(w, h);
    if (!spot) {
      pages.emplace_back(width + kPieceGapMm, height + kPieceGapMm);
      page = pages.size();
      spot = pages.back().find(w, h);
    }
    if (!spot) spot = Spot{{0, 0, w, h}, 0, false};  // cannot happen: fits() held for this box
    pages[page - 1].place(spot->rect);
    plan.placements[static_cast<std::size_t>(i)] = {static_cast<int>(page), *spot};
  }
  plan.pages = static_cast<int>(pages.size());
  return plan;
}

}  // namespace

std::vector<Vec2d> piece_points(const Net& net, int piece) {
  std::vector<Vec2d> points;
  for (const std::uint32_t f : net.pieces[static_cast<std::size_t>(piece)].faces)
    points.insert(points.end(), net.corners[f].begin(), net.corners[f].end());
  for (const Tab& tab : net.tabs)
    if (tab.face < net.face_piece.size() && net.face_piece[tab.face] == piece)
      points.insert(points.end(), tab.polygon.begin(), tab.polygon.end());
  return points;
}

Status pack_pieces(Net& net) {
  const Sheet& sheet = net.sheet;
  const double width = sheet.width_mm - 2 * sheet.margin_mm;
  const double height = sheet.height_mm - 2 * sheet.margin_mm;
  if (!std::isfinite(width) || !std::isfinite(height) || !(sheet.margin_mm >= 0) || !(width > 0) || !(height > 0))
    return fail(ErrorKind::invalid_input, fmt::format("{} ({} x {} mm) with {} mm margins leaves no printable area",
                                                      sheet.name, sheet.width_mm, sheet.height_mm, sheet.margin_mm));
  if (net.face_piece.size() != net.corners.size())
    return fail(
        fmt::format("the net has {} faces but {} face-to-piece entries", net.corners.size(), net.face_piece.size()));
  for (const Tab& tab : net.tabs)
    if (tab.face >= net.corners.size())
      return fail(fmt::format("a tab names face {}, the net has {}", tab.face, net.corners.size()));
  for (const int p : net.face_piece)
    if (p < 0 || p >= static_cast<int>(net.pieces.size()))
      return fail(fmt::format("a face names piece index {}, the net has {} pieces", p, net.pieces.size()));

  const int n = static_cast<int>(net.pieces.size());
  std::vector<Box> boxes(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const Piece& piece = net.pieces[static_cast<std::size_t>(i)];
    const std::vector<Vec2d> points = piece_points(net, i);
    if (points.empty()) return fail(fmt::format("piece {} has no faces", piece.number));
    for (const Vec2d& p : points)
      if (!std::isfinite(p[0]) || !std::isfinite(p[1]))
        return fail(fmt::format("piece {} has a non-finite corner ({}, {})", piece.number, p[0], p[1]));
    Box smallest;
    const auto box = best_box(convex_hull(points), width, height, smallest);
    if (!box)
      return fail(ErrorKind::invalid_input,
                  fmt::format("piece {} ({} faces, tabs included) is {:.1f} x {:.1f} mm at its smallest, the "
                              "printable area of {} with {:g} mm margins is {:.1f} x {:.1f} mm",
                              piece.number, piece.faces.size(), smallest.w, smallest.h, sheet.name, sheet.margin_mm,
                              width, height));
    boxes[static_cast<std::size_t>(i)] = *box;
  }

  // Three orders (largest area, longest side, tallest first); the one needing fewest pages wins,
  // the first of equals.
  const auto by = [&](auto key) {
    std::vector<int> order(static_cast<std::size_t>(n));
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
      return key(boxes[static_cast<std::size_t>(a)]) > key(boxes[static_cast<std::size_t>(b)]);
    });
    return order;
  };
  std::optional<Plan> best;
  for (const std::vector<int>& order :
       {by([](const Box& b) { return b.w * b.h; }), by([](const Box& b) { return std::max(b.w, b.h); }),
        by([](const Box& b) { return std::min(b.w, b.h); })}) {
    Plan plan = plan_pages(boxes, order, width, height);
    if (!best || plan.pages < best->pages) best = std::move(plan);
  }
  for (int i = 0; i < n; ++i) {
    const Placement& p = best->placements[static_cast<std::size_t>(i)];
    const Box& b = boxes[static_cast<std::size_t>(i)];
    transform_piece(net, i, b.angle, p.spot.turn, sheet.margin_mm + p.spot.rect.x, sheet.margin_mm + p.spot.rect.y);
    net.pieces[static_cast<std::size_t>(i)].page = p.page;
  }
  net.pages = best->pages;
  return ok();
}

}  // namespace ae::papercraft
