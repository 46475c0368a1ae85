// SPDX-License-Identifier: GPL-2.0-or-later
// Repair the few topological defects of saved isosurfaces (InVesalius' surface_0.vtp has
// vertices where two sheets touch and one pair of triangles wound against each other), so
// that half-edge code such as OpenMesh's decimater accepts the mesh.
#pragma once

#include <cstddef>

#include "pipeline/mesh/tri_mesh.h"

namespace ae::volume {

struct ManifoldFixReport {
  std::size_t flipped = 0;         // triangles re-wound to agree with their neighbours
  std::size_t dropped = 0;         // triangles that could be added neither way (third on an edge)
  std::size_t split_vertices = 0;  // extra vertex copies made at non-manifold vertices
};

/// Make a welded mesh edge- and vertex-manifold with consistent winding where possible:
/// triangles are taken in order; one that repeats a directed edge is flipped if that helps and
/// dropped otherwise; then each vertex whose triangles form several fans gets one copy per
/// extra fan. Positions are not moved.
/// @param[in]  mesh    welded mesh, indices in range
/// @param[out] report  if not null, what was changed
/// @return the repaired mesh (same source)
[[nodiscard]] mesh::TriMesh make_manifold(const mesh::TriMesh& mesh, ManifoldFixReport* report = nullptr);

}  // namespace ae::volume
