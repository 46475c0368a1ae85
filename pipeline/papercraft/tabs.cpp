// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/papercraft/tabs.h"

#include <algorithm>
#include <cmath>

namespace ae::papercraft {

double full_tab_height(double edge_mm, double tab_mm) { return std::min(tab_mm, kTabEdgeFraction * edge_mm); }

std::array<Vec2d, 4> tab_trapezoid(const Vec2d& a, const Vec2d& b, const Vec2d& opposite, double height) {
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
