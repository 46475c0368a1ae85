// SPDX-License-Identifier: GPL-2.0-or-later
// Drop triangles that have no area, so topology and normals are well defined.
#pragma once

#include <cstddef>

#include "pipeline/mesh/tri_mesh.h"

namespace ae::mesh {

/// Whether a triangle is degenerate: a repeated index, or an area of (numerically) zero, i.e.
/// |cross(b-a, c-a)| <= 1e-12 × (longest edge)², computed in double.
/// @param[in] mesh  mesh holding the triangle (indices must be in range)
/// @param[in] t     the triangle
[[nodiscard]] bool is_degenerate(const TriMesh& mesh, const Triangle& t);

/// Remove degenerate triangles (see is_degenerate) and the vertices only they used.
/// @param[in]  mesh           any mesh with valid indices
/// @param[out] removed_count  if not null, receives the number of triangles removed
/// @return the cleaned mesh (same source, vertex order kept)
[[nodiscard]] TriMesh remove_degenerate(const TriMesh& mesh, std::size_t* removed_count = nullptr);

}  // namespace ae::mesh
