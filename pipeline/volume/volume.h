// SPDX-License-Identifier: GPL-2.0-or-later
// Voxel grids: the CT volume as stored (int16 Hounsfield units) and a float scalar field for
// isosurfacing. Both are x-fastest; voxel (i, j, k) sits at origin + (i, j, k) * spacing in the
// grid frame (millimetres, axes along the array axes; see patient_frame.h for anatomy).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace ae::volume {

struct Volume {
  std::array<int, 3> dims{0, 0, 0};              // voxels along x, y, z
  std::array<double, 3> spacing_mm{1.0, 1.0, 1.0};
  std::array<double, 3> origin_mm{0.0, 0.0, 0.0};
  std::vector<std::int16_t> voxels;              // dims[0]*dims[1]*dims[2], x fastest (HU for CT)

  [[nodiscard]] std::size_t count() const {
    return static_cast<std::size_t>(dims[0]) * static_cast<std::size_t>(dims[1]) * static_cast<std::size_t>(dims[2]);
  }
  [[nodiscard]] std::size_t index(int i, int j, int k) const {
    return (static_cast<std::size_t>(k) * static_cast<std::size_t>(dims[1]) + static_cast<std::size_t>(j)) *
               static_cast<std::size_t>(dims[0]) +
           static_cast<std::size_t>(i);
  }
  [[nodiscard]] double voxel_volume_mm3() const { return spacing_mm[0] * spacing_mm[1] * spacing_mm[2]; }
};

/// The same grid as a float field (any units), for isosurfaces of smoothed masks and analytic tests.
struct ScalarField {
  std::array<int, 3> dims{0, 0, 0};
  std::array<double, 3> spacing_mm{1.0, 1.0, 1.0};
  std::array<double, 3> origin_mm{0.0, 0.0, 0.0};
  std::vector<float> values;  // x fastest

  [[nodiscard]] std::size_t count() const {
    return static_cast<std::size_t>(dims[0]) * static_cast<std::size_t>(dims[1]) * static_cast<std::size_t>(dims[2]);
  }
};

/// A binary mask on a volume's grid (1 = in), x fastest.
struct Mask {
  std::array<int, 3> dims{0, 0, 0};
  std::array<double, 3> spacing_mm{1.0, 1.0, 1.0};
  std::array<double, 3> origin_mm{0.0, 0.0, 0.0};
  std::vector<std::uint8_t> in;

  [[nodiscard]] std::size_t count() const {
    return static_cast<std::size_t>(dims[0]) * static_cast<std::size_t>(dims[1]) * static_cast<std::size_t>(dims[2]);
  }
};

}  // namespace ae::volume
