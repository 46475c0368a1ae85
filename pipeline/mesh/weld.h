// SPDX-License-Identifier: GPL-2.0-or-later
// Merge coincident vertices so that topology (closedness, unfolding) sees one vertex per position.
#pragma once

#include "pipeline/mesh/tri_mesh.h"

namespace ae::mesh {

/// Merge vertices that lie within `tolerance_mm` of an earlier kept vertex (hash grid of cells
/// 4 × tolerance wide; a neighbouring cell is searched only when the point is within the
/// tolerance of that side) and drop vertices no triangle uses. Vertices keep the order of their first use; triangles keep their order and
/// winding (a triangle may become degenerate: see remove_degenerate).
/// @param[in] mesh          any mesh (#V positions in mm, #F triangles)
/// @param[in] tolerance_mm  merge distance in mm; 0 merges bit-identical positions only
/// @return the welded mesh (same source)
[[nodiscard]] TriMesh weld(const TriMesh& mesh, float tolerance_mm = 1e-5f);

}  // namespace ae::mesh
