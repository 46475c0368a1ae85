// SPDX-License-Identifier: GPL-2.0-or-later
// Reader for legacy VTK files (.vtk) holding DATASET POLYDATA, ASCII or BINARY (big-endian).
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "firmware_iface/core/result.h"
#include "pipeline/mesh/tri_mesh.h"

namespace ae::mesh {

/// Read a legacy VTK POLYDATA file into a triangle mesh (units as stored, taken as mm).
/// POINTS (float or double), POLYGONS (triangulated as fans) and TRIANGLE_STRIPS (every second
/// strip triangle flipped so all share the strip's winding; repeated-index stitching triangles
/// dropped). VERTICES, LINES, POINT_DATA/CELL_DATA attributes, FIELD and METADATA blocks are
/// skipped. Cells may be in the classic "n i0 i1 ..." layout or the VTK 5.1 OFFSETS/CONNECTIVITY one.
/// @param[in] file  path of the .vtk file
/// @return the mesh with source = file, or an error such as
///         `failed to read "x.vtk": line 5: POINTS count 100 but file ends after 37 points`
[[nodiscard]] Result<TriMesh> read_vtk_legacy(const std::filesystem::path& file);

/// The same for a file already in memory.
/// @param[in] bytes  whole file contents
/// @param[in] name   name used in error messages and as TriMesh::source
[[nodiscard]] Result<TriMesh> read_vtk_legacy_buffer(std::string_view bytes, const std::string& name);

}  // namespace ae::mesh
