// SPDX-License-Identifier: GPL-2.0-or-later
// One entry point for every mesh file the pipeline accepts.
#pragma once

#include <filesystem>

#include "firmware_iface/core/result.h"
#include "pipeline/mesh/tri_mesh.h"

namespace ae::mesh {

/// Read a triangle mesh, choosing the reader by extension (case-insensitive):
/// .obj .stl (ASCII or binary) .ply .off through OpenMesh (polygons triangulated as fans),
/// .vtk (legacy, read_vtk_legacy.h), .vtp (VTK XML PolyData, read_vtp.h).
/// Coordinates are taken as millimetres (no scaling). Vertices are not welded (see weld.h).
/// @param[in] file  path of the mesh file
/// @return the mesh (source = file) or an error naming the file, e.g.
///         `failed to read "a.obj": no triangles`, `failed to read "a.ply": vertex 3 has a
///         non-finite coordinate (nan, 0, 0)`, `failed to read "a.xyz": unknown extension ".xyz" ...`
[[nodiscard]] Result<TriMesh> read_mesh(const std::filesystem::path& file);

}  // namespace ae::mesh
