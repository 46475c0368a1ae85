// SPDX-License-Identifier: GPL-2.0-or-later
// The per-fragment transmission factor of the X-ray product model (render_layers.h), shared by the
// CPU renderer and mirrored in the GL fragment shader (gl_renderer.cpp), so both compute one formula.
#pragma once

#include <algorithm>
#include <cmath>

namespace ae::render {

struct ShadingOptions {
  double opacity = 0.35;          // a in [0, 1]: absorption of one surface crossing at w = 1
  double edge_weight_min = 0.35;  // w_min in [0, 1]: weight of a surface facing the viewer
  double edge_exponent = 2.0;     // k >= 0: how fast the weight rises toward grazing incidence
};

/// w(c) = w_min + (1 − w_min)·(1 − c)^k for c = |n·v| in [0, 1] (clamped).
[[nodiscard]] inline double edge_weight(double c, const ShadingOptions& s) {
  const double g = 1.0 - std::clamp(c, 0.0, 1.0);
  const double p = g > 0 ? std::pow(g, s.edge_exponent) : (s.edge_exponent == 0 ? 1.0 : 0.0);
  return s.edge_weight_min + (1.0 - s.edge_weight_min) * p;
}

/// The factor one fragment multiplies the transmission with: 1 − a·w(c).
[[nodiscard]] inline double fragment_factor(double c, const ShadingOptions& s) {
  return 1.0 - s.opacity * edge_weight(c, s);
}

}  // namespace ae::render
