// SPDX-License-Identifier: GPL-2.0-or-later
// The paper mesh (issue 9 §1): the bounding box of all layers, triangulated and subdivided towards a
// target count, shrink-wrapped onto the union of the structures and offset outwards, so that it is
// closed, genus 0, well shaped and encloses every structure. Plus, with the same connectivity, one
// mesh wrapped onto each layer alone (the surface each structure's texture is projected from).
#pragma once

#include <vector>

#include "firmware_iface/core/result.h"
#include "pipeline/mesh/tri_mesh.h"

namespace ae::papercraft {

/// Largest target_triangles accepted (several thousand faces is the most a folded model wants).
inline constexpr int kMaxPaperTriangles = 20000;
/// Largest offset_mm accepted.
inline constexpr double kMaxPaperOffsetMm = 500;
/// Largest min_angle_deg accepted (a closed mesh cannot in general keep every angle above 30°).
inline constexpr double kMaxPaperMinAngleDeg = 30;

struct PaperMeshOptions {
  int target_triangles = 48;  // 12·4^k are exact subdivisions; other counts: the next level up, decimated
                              // (a closed genus-0 mesh has an even count: odd targets round up by one)
  double offset_mm = 5;       // pushed out along the normal: the wrap settles this far outside the structures
  double min_angle_deg = 15;  // guard: no triangle below it after relaxation
};

struct PaperMeshes {
  mesh::TriMesh paper;  // closed, genus 0, encloses every structure
  std::vector<mesh::TriMesh>
      wrapped;               // per layer: same vertex count and triangles as paper, wrapped onto that layer alone
  double min_angle_deg = 0;  // smallest triangle angle of the paper mesh (for the report)
};

/// The triangle count make_paper_meshes produces for a target: the target, plus one when it is odd.
[[nodiscard]] int paper_triangle_count(int target_triangles);

/// layers: one entry per structure (its meshes). Errors name the problem (empty scene, NaN, count out of range).
/// @param[in] layers   per layer its meshes (not null, finite coordinates, at least one triangle per layer)
/// @param[in] options  target count in [12, kMaxPaperTriangles], offset in [0, kMaxPaperOffsetMm] mm,
///                     minimum angle in [0, kMaxPaperMinAngleDeg] degrees
/// @return the paper and wrapped meshes, or an error (invalid_input for bad input; failed when the
///         paper cannot be made to enclose every structure vertex or keep the angle guard)
[[nodiscard]] Result<PaperMeshes> make_paper_meshes(const std::vector<std::vector<const mesh::TriMesh*>>& layers,
                                                    const PaperMeshOptions& options);

}  // namespace ae::papercraft
