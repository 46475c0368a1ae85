// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/papercraft/overlap_2d.h"

#include <algorithm>
#include <cmath>

namespace ae::papercraft {
namespace {

// Products of two 1e-6 mm coordinates overflow int64. (`using` would draw -Wpedantic.)
__extension__ typedef __int128 Int128;  // NOLINT(modernize-use-using)

/// Twice the signed area's sign: the orientation of a convex polygon (0 when degenerate).
int polygon_sign(const IPoly& poly) {
  Int128 twice_area = 0;
  for (int i = 0; i < poly.n; ++i) {
    const IPoint& a = poly.p[static_cast<std::size_t>(i)];
    const IPoint& b = poly.p[static_cast<std::size_t>((i + 1) % poly.n)];
    twice_area += static_cast<Int128>(a.x) * b.y - static_cast<Int128>(b.x) * a.y;
  }
  return (twice_area > 0) - (twice_area < 0);
}

/// Whether some edge line of `a` has all of `b` on its outer closed side.
bool has_separating_edge(const IPoly& a, int sign_a, const IPoly& b) {
  for (int i = 0; i < a.n; ++i) {
    const IPoint& p = a.p[static_cast<std::size_t>(i)];
    const IPoint& q = a.p[static_cast<std::size_t>((i + 1) % a.n)];
    bool separated = true;
    for (int j = 0; j < b.n && separated; ++j)
      separated = orientation(p, q, b.p[static_cast<std::size_t>(j)]) * sign_a <= 0;
    if (separated) return true;
  }
  return false;
}

double cross(const Vec2d& o, const Vec2d& a, const Vec2d& b) {
  return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
}

}  // namespace

IPoint snap(const Vec2d& p) { return {std::llround(p[0] * kSnapPerMm), std::llround(p[1] * kSnapPerMm)}; }

IPoly snap_poly(const Vec2d* points, int n) {
  IPoly poly;
  poly.n = n;
  for (int i = 0; i < n; ++i) poly.p[static_cast<std::size_t>(i)] = snap(points[i]);
  return poly;
}

IBox box_of(const IPoly& poly) {
  IBox box{poly.p[0].x, poly.p[0].y, poly.p[0].x, poly.p[0].y};
  for (int i = 1; i < poly.n; ++i) {
    const IPoint& p = poly.p[static_cast<std::size_t>(i)];
    box.min_x = std::min(box.min_x, p.x);
    box.min_y = std::min(box.min_y, p.y);
    box.max_x = std::max(box.max_x, p.x);
    box.max_y = std::max(box.max_y, p.y);
  }
  return box;
}

int orientation(const IPoint& a, const IPoint& b, const IPoint& c) {
  const Int128 d = static_cast<Int128>(b.x - a.x) * (c.y - a.y) - static_cast<Int128>(b.y - a.y) * (c.x - a.x);
  return (d > 0) - (d < 0);
}

// Separating axis theorem for convex polygons: interiors are disjoint exactly when an edge line of one
// of them leaves the other entirely on its closed outer side.
bool interiors_overlap(const IPoly& a, const IPoly& b) {
  const int sign_a = polygon_sign(a), sign_b = polygon_sign(b);
  if (sign_a == 0 || sign_b == 0) return false;
  return !has_separating_edge(a, sign_a, b) && !has_separating_edge(b, sign_b, a);
}

std::vector<Vec2d> convex_hull(std::vector<Vec2d> points) {
  std::sort(points.begin(), points.end());
  points.erase(std::unique(points.begin(), points.end()), points.end());
  if (points.size() < 3) return points;
  std::vector<Vec2d> hull(2 * points.size());
  std::size_t k = 0;
  for (const Vec2d& p : points) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], p) <= 0) --k;
    hull[k++] = p;
  }
  for (std::size_t i = points.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && cross(hull[k - 2], hull[k - 1], points[i]) <= 0) --k;
    hull[k++] = points[i];
  }
  hull.resize(k - 1);
  return hull;
}

bool fits_rectangle(const std::vector<Vec2d>& hull, double width, double height) {
  if (hull.empty()) return true;
  double min_x = hull[0][0], max_x = min_x, min_y = hull[0][1], max_y = min_y;
  for (const Vec2d& p : hull) {
    min_x = std::min(min_x, p[0]);
    max_x = std::max(max_x, p[0]);
    min_y = std::min(min_y, p[1]);
    max_y = std::max(max_y, p[1]);
  }
  if (std::hypot(max_x - min_x, max_y - min_y) <= std::min(width, height)) return true;
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const Vec2d& a = hull[i];
    const Vec2d& b = hull[(i + 1) % hull.size()];
    const double len = std::hypot(b[0] - a[0], b[1] - a[1]);
    if (len <= 0) continue;
    const double ux = (b[0] - a[0]) / len, uy = (b[1] - a[1]) / len;
    double lo_u = 0, hi_u = 0, lo_v = 0, hi_v = 0;
    for (const Vec2d& p : hull) {
      const double du = (p[0] - a[0]) * ux + (p[1] - a[1]) * uy;
      const double dv = -(p[0] - a[0]) * uy + (p[1] - a[1]) * ux;
      lo_u = std::min(lo_u, du);
      hi_u = std::max(hi_u, du);
      lo_v = std::min(lo_v, dv);
      hi_v = std::max(hi_v, dv);
    }
    const double w = hi_u - lo_u, h = hi_v - lo_v;
    if ((w <= width && h <= height) || (w <= height && h <= width)) return true;
  }
  return false;
}

}  // namespace ae::papercraft
