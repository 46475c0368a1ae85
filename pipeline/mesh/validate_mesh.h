// SPDX-License-Identifier: GPL-2.0-or-later
// The sanity checks every reader applies before handing a mesh out.
#pragma once

#include "firmware_iface/core/result.h"
#include "pipeline/mesh/tri_mesh.h"

namespace ae::mesh {

/// Check that a freshly read mesh is usable: at least one triangle, every coordinate finite,
/// every index in range.
/// @param[in] mesh  any mesh
/// @return ok, or an error without file context ("no triangles", "vertex 7 has a non-finite
///         coordinate (nan, 0, 1)", "triangle 3 references vertex 12 but there are 8 vertices");
///         callers prepend the file
[[nodiscard]] Status validate_mesh(const TriMesh& mesh);

}  // namespace ae::mesh
