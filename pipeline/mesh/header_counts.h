// SPDX-License-Identifier: GPL-2.0-or-later
// Counts claimed by a mesh file's header, checked against the bytes that follow, so a header
// claiming 4 000 000 000 vertices is refused before OpenMesh allocates for them.
#pragma once

#include <string_view>

#include "firmware_iface/core/result.h"

namespace ae::mesh {

/// Check the element counts in a PLY header, a binary STL's triangle count or an OFF header
/// against the size of the data that follows (each element needs at least its smallest
/// encoding: a binary record's size, or two characters per ASCII value).
/// @param[in] bytes  the whole file
/// @param[in] ext    ".ply", ".stl" or ".off" (lower case); other extensions pass
/// @return ok, or an error without the file name ("header claims 4000000000 vertices, which
///         need at least 24000000000 bytes, but 120 bytes follow the header")
[[nodiscard]] Status check_header_counts(std::string_view bytes, std::string_view ext);

}  // namespace ae::mesh
