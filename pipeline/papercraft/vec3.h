// SPDX-License-Identifier: GPL-2.0-or-later
// Double-precision 3D vectors for the paper-mesh stages (the mesh stores floats; the wrap computes
// in double so that small moves and angle checks are not lost to rounding).
#pragma once

#include <array>
#include <cmath>

#include "pipeline/mesh/tri_mesh.h"

namespace ae::papercraft {

using Vec3d = std::array<double, 3>;

[[nodiscard]] inline Vec3d operator+(const Vec3d& a, const Vec3d& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
[[nodiscard]] inline Vec3d operator-(const Vec3d& a, const Vec3d& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
[[nodiscard]] inline Vec3d operator*(double s, const Vec3d& a) { return {s * a[0], s * a[1], s * a[2]}; }
[[nodiscard]] inline double dot(const Vec3d& a, const Vec3d& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
[[nodiscard]] inline Vec3d cross(const Vec3d& a, const Vec3d& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
[[nodiscard]] inline double norm(const Vec3d& a) { return std::sqrt(dot(a, a)); }
[[nodiscard]] inline Vec3d to_vec3d(const mesh::Vec3f& p) { return {p[0], p[1], p[2]}; }
[[nodiscard]] inline mesh::Vec3f to_vec3f(const Vec3d& p) {
  return {static_cast<float>(p[0]), static_cast<float>(p[1]), static_cast<float>(p[2])};
}

}  // namespace ae::papercraft
