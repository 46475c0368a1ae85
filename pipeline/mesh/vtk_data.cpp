// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/mesh/vtk_data.h"

#include <bit>

namespace ae::mesh {

std::size_t vtk_scalar_size(VtkScalar s) {
  switch (s) {
    case VtkScalar::int8: case VtkScalar::uint8: case VtkScalar::bit: return 1;
    case VtkScalar::int16: case VtkScalar::uint16: return 2;
    case VtkScalar::int32: case VtkScalar::uint32: case VtkScalar::float32: return 4;
    case VtkScalar::int64: case VtkScalar::uint64: case VtkScalar::float64: return 8;
  }
  return 1;
}

std::int64_t vtk_index(double v) {
  constexpr double kLimit = 4611686018427387904.0;  // 2^62
  if (v >= kLimit) return std::int64_t{1} << 62;
  if (!(v > -kLimit)) return -(std::int64_t{1} << 62);  // also NaN
  return static_cast<std::int64_t>(v);
}

double load_vtk_scalar(const unsigned char* p, VtkScalar s, bool big_endian) {
  const std::size_t size = vtk_scalar_size(s);
  std::uint64_t u = 0;
  if (big_endian)
    for (std::size_t i = 0; i < size; ++i) u = (u << 8) | p[i];
  else
    for (std::size_t i = size; i-- > 0;) u = (u << 8) | p[i];
  switch (s) {
    case VtkScalar::int8: return static_cast<std::int8_t>(u);
    case VtkScalar::uint8: case VtkScalar::bit: return static_cast<double>(u);
    case VtkScalar::int16: return static_cast<std::int16_t>(u);
    case VtkScalar::uint16: return static_cast<double>(u);
    case VtkScalar::int32: return static_cast<std::int32_t>(u);
    case VtkScalar::uint32: return static_cast<double>(u);
    case VtkScalar::int64: return static_cast<double>(static_cast<std::int64_t>(u));
    case VtkScalar::uint64: return static_cast<double>(u);
    case VtkScalar::float32: return std::bit_cast<float>(static_cast<std::uint32_t>(u));
    case VtkScalar::float64: return std::bit_cast<double>(u);
  }
  return 0.0;
}

}  // namespace ae::mesh
