// SPDX-License-Identifier: GPL-2.0-or-later
// Reader for VTK XML PolyData (.vtp).
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "firmware_iface/core/result.h"
#include "pipeline/mesh/tri_mesh.h"

namespace ae::mesh {

/// Read a VTK XML PolyData file. Supported: byte_order Little/BigEndian, header_type UInt32 or
/// UInt64, compressor vtkZLibDataCompressor (or none); DataArray format ascii, binary (base64)
/// and appended (raw or base64). Points become positions, Polys are triangulated as fans,
/// Strips are unrolled with every second triangle flipped; Verts, Lines and point/cell data
/// are skipped. Several Pieces are concatenated.
/// @param[in] file  path of the .vtp file
/// @return the mesh (source = file) or an error naming the file and the line of the element
[[nodiscard]] Result<TriMesh> read_vtp(const std::filesystem::path& file);

/// The same for a document already in memory (e.g. a member of a tar archive).
/// @param[in] xml   whole document
/// @param[in] name  name used in error messages and as TriMesh::source
[[nodiscard]] Result<TriMesh> read_vtp_buffer(std::string_view xml, const std::string& name);

}  // namespace ae::mesh
