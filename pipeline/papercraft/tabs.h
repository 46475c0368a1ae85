// SPDX-License-Identifier: GPL-2.0-or-later
// The glue-tab shape: a trapezoid on a cut edge, outside its face, with 55° sides. Its height is the
// requested tab height, at most 40 % of its base (so the top stays > 40 % of the base). The candidates,
// tried in order on one side and then on the partner edge: the whole edge at full, half and quarter
// height, then the half of the edge away from either end (where the gap to a neighbour opens up).
#pragma once

#include <array>

#include "pipeline/papercraft/net.h"

namespace ae::papercraft {

inline constexpr double kTabSideDeg = 55;                              // angle between the base and each slanted side
inline constexpr double kTabEdgeFraction = 0.4;                        // full height at most this fraction of the edge
inline constexpr std::array<double, 3> kTabShrink = {1.0, 0.5, 0.25};  // tried in this order, each side

/// Where a tab sits on its edge: the base from `from` to `to` (fractions of the edge, a = 0, b = 1).
struct TabShape {
  double height = 0, from = 0, to = 1;
};

/// The full tab height for an edge of `edge_mm`: min(tab_mm, kTabEdgeFraction · edge_mm).
[[nodiscard]] double full_tab_height(double edge_mm, double tab_mm);

/// The candidate shapes for an edge of `edge_mm`, in the order they are tried (9: see above).
[[nodiscard]] std::array<TabShape, 9> tab_shapes(double edge_mm, double tab_mm);

/// The trapezoid: its base (on a-b, from `shape.from` to `shape.to`), then the two top corners, on the
/// side of line a-b away from `opposite` (the face's third corner), `shape.height` mm high.
[[nodiscard]] std::array<Vec2d, 4> tab_trapezoid(const Vec2d& a, const Vec2d& b, const Vec2d& opposite,
                                                 const TabShape& shape);

}  // namespace ae::papercraft
