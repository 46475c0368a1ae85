// SPDX-License-Identifier: GPL-2.0-or-later
// The glue-tab shape: a trapezoid on a cut edge, outside its face, with 55° sides. Its height is the
// requested tab height, at most 40 % of the edge (so the top stays > 40 % of the base); when it
// collides the unfolder tries half and a quarter of that height, then the partner edge (unfold.cpp).
#pragma once

#include <array>

#include "pipeline/papercraft/net.h"

namespace ae::papercraft {

inline constexpr double kTabSideDeg = 55;                              // angle between the base and each slanted side
inline constexpr double kTabEdgeFraction = 0.4;                        // full height at most this fraction of the edge
inline constexpr std::array<double, 3> kTabShrink = {1.0, 0.5, 0.25};  // tried in this order, each side

/// The full tab height for an edge of `edge_mm`: min(tab_mm, kTabEdgeFraction · edge_mm).
[[nodiscard]] double full_tab_height(double edge_mm, double tab_mm);

/// The trapezoid a, b, then the two top corners, on the side of line a-b away from `opposite` (the
/// face's third corner), `height` mm high.
[[nodiscard]] std::array<Vec2d, 4> tab_trapezoid(const Vec2d& a, const Vec2d& b, const Vec2d& opposite, double height);

}  // namespace ae::papercraft
