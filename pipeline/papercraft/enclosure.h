// SPDX-License-Identifier: GPL-2.0-or-later
// Is a point inside a closed triangle mesh? The winding number counted along a vertical ray, with
// a symbolic perturbation of the point for rays through edges or vertices, so that every ray crosses
// a closed surface consistently (robust where a plain ray-parity test double-counts a shared edge).
#pragma once

#include <cstddef>
#include <vector>

#include "pipeline/mesh/tri_mesh.h"

namespace ae::papercraft {

/// A closed mesh prepared for many inside tests (its triangles binned on an x-y grid).
class InsideTest {
 public:
  explicit InsideTest(const mesh::TriMesh& closed);
  /// Winding number of the closed mesh around p: 1 inside an outward-oriented mesh, 0 outside
  /// (points exactly on the surface may give either).
  [[nodiscard]] int winding_number(const mesh::Vec3f& p) const;

 private:
  const mesh::TriMesh& mesh_;
  mesh::Box3 box_;
  int cells_ = 1;
  std::vector<std::vector<std::size_t>> grid_;  // triangles whose x-y bounds touch each cell
  [[nodiscard]] int cell(float v, int axis) const;
};

/// Indices into `points` of those not inside `closed` (winding number 0).
[[nodiscard]] std::vector<std::size_t> points_outside(const mesh::TriMesh& closed,
                                                      const std::vector<mesh::Vec3f>& points);

}  // namespace ae::papercraft
