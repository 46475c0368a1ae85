// SPDX-License-Identifier: GPL-2.0-or-later
// Exact 2D predicates for the unfolder: coordinates snapped to a 1e-6 mm integer grid, orientation
// tests in 128-bit integers, so "do these two convex polygons overlap" has one true answer. Touching
// along an edge or at a vertex is not overlapping. Plus the convex hull and the "fits a rectangle in
// some rotation" test (rotating the hull onto each of its edges, as the minimum-area box does).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "pipeline/papercraft/net.h"

namespace ae::papercraft {

inline constexpr double kSnapPerMm = 1e6;  // grid of the exact predicates: 1 nm

struct IPoint {
  std::int64_t x = 0, y = 0;
};
struct IBox {
  std::int64_t min_x = 0, min_y = 0, max_x = 0, max_y = 0;
};
/// A convex polygon of 3 or 4 corners (a face or a tab), either orientation.
struct IPoly {
  std::array<IPoint, 4> p{};
  int n = 0;
};

[[nodiscard]] IPoint snap(const Vec2d& p);
[[nodiscard]] IPoly snap_poly(const Vec2d* points, int n);
[[nodiscard]] IBox box_of(const IPoly& poly);
/// Boxes whose interiors meet (touching boxes cannot hold overlapping polygons).
[[nodiscard]] inline bool boxes_overlap(const IBox& a, const IBox& b) {
  return a.min_x < b.max_x && b.min_x < a.max_x && a.min_y < b.max_y && b.min_y < a.max_y;
}
/// Sign of the cross product (b - a) x (c - a), exactly: 1, 0 or -1.
[[nodiscard]] int orientation(const IPoint& a, const IPoint& b, const IPoint& c);
/// Whether the interiors of two convex polygons intersect (exact; a zero-area polygon has no interior).
[[nodiscard]] bool interiors_overlap(const IPoly& a, const IPoly& b);

/// Convex hull, counter-clockwise in the usual y-up sense, no collinear points.
[[nodiscard]] std::vector<Vec2d> convex_hull(std::vector<Vec2d> points);
/// Whether the hull fits a width x height rectangle in a rotation aligned with one of its edges (or in
/// any rotation, when its bounding box's diagonal is shorter than both sides).
[[nodiscard]] bool fits_rectangle(const std::vector<Vec2d>& hull, double width, double height);

}  // namespace ae::papercraft
