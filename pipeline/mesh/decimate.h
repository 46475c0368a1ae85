// SPDX-License-Identifier: GPL-2.0-or-later
// Reduce triangle counts (quadric edge collapse) before unfolding or rendering.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "firmware_iface/core/result.h"
#include "pipeline/mesh/tri_mesh.h"

namespace ae::mesh {

/// Set exactly one of the two.
struct DecimateTarget {
  std::optional<std::size_t> triangles;  // absolute triangle count
  std::optional<double> ratio;           // fraction of the input's triangles, in (0, 1]
};

/// Decimate with OpenMesh's Decimater: ModQuadric (error quadrics, priority) plus
/// ModNormalFlipping (rejects collapses that flip a face normal by more than 60°). Edge
/// collapses never open a closed mesh, so closed stays closed. The result has the target
/// count within 1 % (or one triangle); a target at or above the input returns the input.
/// @param[in] mesh    welded, edge-manifold mesh in mm (see weld.h and check.h)
/// @param[in] target  triangles or ratio
/// @return the decimated mesh (same source), or an error naming the mesh: bad target, a target
///         below 4 triangles for a closed mesh, a non-manifold input, or a target the
///         collapses could not reach
[[nodiscard]] Result<TriMesh> decimate(const TriMesh& mesh, const DecimateTarget& target);

/// Decimate many meshes in parallel (largest first), each to the same target (a ratio is per mesh).
/// @param[in] meshes   inputs
/// @param[in] target   as for decimate
/// @param[in] threads  most worker threads, 0 = parallel::worker_limit()
/// @return results in input order, or the error of a failing mesh (the largest one that failed)
[[nodiscard]] Result<std::vector<TriMesh>> decimate_all(const std::vector<TriMesh>& meshes,
                                                        const DecimateTarget& target, unsigned threads = 0);

}  // namespace ae::mesh
