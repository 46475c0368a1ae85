// SPDX-License-Identifier: GPL-2.0-or-later
// The paper mesh as the unfolder sees it: every 3D edge once with its two faces and signed fold
// angle, and the checks that make a mesh unfoldable (closed, edge- and vertex-manifold, oriented
// outwards, genus 0, no degenerate face). Pure functions over a TriMesh.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "firmware_iface/core/result.h"
#include "pipeline/mesh/tri_mesh.h"
#include "pipeline/papercraft/net.h"

namespace ae::papercraft {

struct MeshTopology {
  std::vector<NetEdge> edges;                            // kind is mountain/valley/flat (never cut here)
  std::vector<std::array<std::uint32_t, 3>> face_edges;  // per face, side s (corner s -> s+1): its edge
  std::vector<std::array<std::uint8_t, 2>> edge_sides;   // per edge: the side index in faces[0], faces[1]
};

/// Signed dihedral angle in degrees across edge a->b, where face 0 runs a->b and face 1 runs b->a,
/// with outward unit normals n0, n1: > 0 convex (mountain), < 0 concave (valley).
double signed_dihedral_deg(const std::array<double, 3>& n0, const std::array<double, 3>& n1,
                           const std::array<double, 3>& a, const std::array<double, 3>& b);

/// The topology check of check_unfoldable(), then every edge with its faces, sides, fold angle and kind
/// (|angle| < flat_fold_deg: flat). Errors name counts and an example element.
Result<MeshTopology> build_topology(const mesh::TriMesh& paper, double flat_fold_deg);

/// The topology check alone (see unfold.h).
Status check_unfoldable(const mesh::TriMesh& paper);

/// Every face fits the sheet's printable area in some rotation; else names the first face that does not.
Status check_faces_fit(const mesh::TriMesh& paper, const Sheet& sheet);

}  // namespace ae::papercraft
