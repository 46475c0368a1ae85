// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/papercraft/tabs.h"

#include <algorithm>
#include <cmath>

namespace ae::papercraft {

double full_tab_height(double edge_mm, double tab_mm) { return std::min(tab_mm, kTabEdgeFraction * edge_mm); }

std::array<TabShape, 9> tab_shapes(double edge_mm, double tab_mm) {
  const double full = full_tab_height(edge_mm, tab_mm), half = full_tab_height(edge_mm / 2, tab_mm);
  std::array<TabShape, 9> shapes{};
  for (std::size_t i = 0; i < kTabShrink.size(); ++i) {
    shapes[i] = {full * kTabShrink[i], 0, 1};
    shapes[3 + 2 * i] = {half * kTabShrink[i], 0.5, 1};
    shapes[4 + 2 * i] = {half * kTabShrink[i], 0, 0.5};
  }
  return shapes;
}

std::array<Vec2d, 4> tab_trapezoid(const Vec2d& edge_a, const Vec2d& edge_b, const Vec2d& opposite,
                                   const TabShape& shape) {
  const double height = shape.height;
  const auto along = [&](double t) {
    if (t == 0) return edge_a;  // the exact corners, so a full-edge tab meets its face edge to edge
    if (t == 1) return edge_b;
    return Vec2d{edge_a[0] + t * (edge_b[0] - edge_a[0]), edge_a[1] + t * (edge_b[1] - edge_a[1])};
  };
  const Vec2d a = along(shape.from), b = along(shape.to);
  const double dx = b[0] - a[0], dy = b[1] - a[1];
  const double len = std::hypot(dx, dy);
  const double ux = dx / len, uy = dy / len;
  double nx = -uy, ny = ux;
  if (nx * (opposite[0] - a[0]) + ny * (opposite[1] - a[1]) > 0) nx = -nx, ny = -ny;  // away from the face
  const double inset = height / std::tan(kTabSideDeg * 3.14159265358979323846 / 180.0);
  return {a, b, Vec2d{b[0] + nx * height - ux * inset, b[1] + ny * height - uy * inset},
          Vec2d{a[0] + nx * height + ux * inset, a[1] + ny * height + uy * inset}};
}

}  // namespace ae::papercraft
