// SPDX-License-Identifier: GPL-2.0-or-later
// What the legacy .vtk and the XML .vtp readers share: VTK's scalar types, binary value loads,
// and the cell-to-triangle rules (polygons as fans, triangle strips with alternating winding).
#pragma once

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "pipeline/mesh/tri_mesh.h"

namespace ae::mesh {

/// VTK's scalar types (legacy names CHAR..DOUBLE, XML names Int8..Float64); `bit` only in legacy files.
enum class VtkScalar { int8, uint8, int16, uint16, int32, uint32, int64, uint64, float32, float64, bit };

/// Bytes of one value (`bit`: 1, as a packed byte).
[[nodiscard]] std::size_t vtk_scalar_size(VtkScalar s);

/// One binary value as double (exact for every index and float coordinate we meet).
/// @param[in] p           vtk_scalar_size(s) bytes
/// @param[in] big_endian  byte order of the file (legacy files are always big-endian)
[[nodiscard]] double load_vtk_scalar(const unsigned char* p, VtkScalar s, bool big_endian);

/// A cell value (count, offset or point index) read as double, as an integer: values beyond
/// ±2^62 and NaN saturate (NaN to the lowest), so range checks reject them without undefined
/// behaviour; fractions are truncated.
[[nodiscard]] std::int64_t vtk_index(double v);

/// Append the triangles of one polygon of n points as a fan around its first point.
/// @param[in] id  id(k) is the mesh index of the polygon's k-th point, k < n
template <typename IdAt>
void append_polygon(std::vector<Triangle>& out, std::size_t n, IdAt id) {
  for (std::size_t k = 1; k + 1 < n; ++k)
    out.push_back({static_cast<std::uint32_t>(id(0)), static_cast<std::uint32_t>(id(k)), static_cast<std::uint32_t>(id(k + 1))});
}

/// Append the triangles of one triangle strip of n points: odd triangles are stored clockwise
/// and are flipped so all agree; triangles with a repeated point (stitching between runs) are dropped.
template <typename IdAt>
void append_strip(std::vector<Triangle>& out, std::size_t n, IdAt id) {
  for (std::size_t k = 0; k + 2 < n; ++k) {
    auto a = static_cast<std::uint32_t>(id(k));
    auto b = static_cast<std::uint32_t>(id(k + 1));
    const auto c = static_cast<std::uint32_t>(id(k + 2));
    if (a == b || b == c || a == c) continue;
    if (k % 2 == 1) std::swap(a, b);
    out.push_back({a, b, c});
  }
}

}  // namespace ae::mesh
