// SPDX-License-Identifier: GPL-2.0-or-later
// The native unfolder: a closed, manifold, genus-0 paper mesh in, a Net out (pieces that never
// overlap, each fitting the printable area with its tabs, one glue tab per cut edge, labels).
// See README.md "## Unfolding" for the algorithm.
#pragma once

#include <cstdint>

#include "firmware_iface/core/result.h"
#include "pipeline/mesh/tri_mesh.h"
#include "pipeline/papercraft/net.h"

namespace ae::papercraft {

struct UnfoldOptions {
  Sheet sheet;                // each piece, tabs included, must fit inside the margins in some rotation
  double tab_mm = 5;          // tab height (>0, finite); narrower than the face is a clear error when no tab fits
  bool single_piece = false;  // search towards one piece within time_budget_s
  double time_budget_s = 10;
  std::uint64_t seed = 1;      // same input + seed -> identical Net
  double flat_fold_deg = 0.5;  // |dihedral| below this: EdgeKind::flat
};

/// Checks the mesh (closed, edge-manifold, vertex-manifold, oriented, genus 0, no degenerate face, every
/// face fits the printable area) with errors naming the problem and an example. Then unfolds: Net with
/// corners piece-local, pieces (page = 0, numbers 1..N, largest first), edges (every 3D edge once, kind,
/// dihedral, labels 1..K on cut edges), tabs (exactly one per cut edge, no tab overlaps any face or tab
/// of its own piece).
Result<Net> unfold(const mesh::TriMesh& paper, const UnfoldOptions& options);

/// The topology check alone (used by unfold, and by the CLI before any work).
Status check_unfoldable(const mesh::TriMesh& paper);

}  // namespace ae::papercraft
