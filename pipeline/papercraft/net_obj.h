// SPDX-License-Identifier: GPL-2.0-or-later
// The two OBJ files an independent checker reads (README "## Net files"): paper.obj, the 3D paper
// mesh, and net.obj, the same faces in the same order laid flat on their pages.
#pragma once

#include <string>

#include "pipeline/mesh/tri_mesh.h"
#include "pipeline/papercraft/net.h"

namespace ae::papercraft {

/// net.obj: for face i (paper order) the vertices 3i+1, 3i+2, 3i+3 (`v x y 0`, page mm: x right,
/// y down from the page's top-left corner) in its triangle's corner order, then the faces in paper
/// order, `f 3i+1 3i+2 3i+3`, each run of faces on one page preceded by `g page-N` (N from 1; a
/// page's group may recur when paper order leaves and comes back). Call after pack_pieces().
[[nodiscard]] std::string net_obj_text(const Net& net);

/// paper.obj: `v x y z` in mm (each float written so it reads back bit-exact), `f a b c` 1-based,
/// counter-clockwise seen from outside, in the mesh's order.
[[nodiscard]] std::string paper_obj_text(const mesh::TriMesh& paper);

}  // namespace ae::papercraft
