// SPDX-License-Identifier: GPL-2.0-or-later
// Taubin's lambda|mu smoothing: removes the voxel ripple of isosurfaces without the shrinkage
// of plain Laplacian smoothing. Only positions move, so a closed manifold stays closed manifold.
#pragma once

#include "pipeline/mesh/tri_mesh.h"

namespace ae::volume {

struct TaubinOptions {
  int iterations = 10;   // lambda + mu steps
  float lambda = 0.5f;   // shrinking step, in (0, 1)
  float mu = -0.53f;     // inflating step, mu < -lambda
};

/// Smooth a mesh with uniform (umbrella) weights over its edge neighbours.
/// @param[in] mesh     any mesh (#V positions in mm, #F triangles); topology is kept
/// @param[in] options  iteration count and step sizes
/// @return the smoothed mesh (same triangles and source)
[[nodiscard]] mesh::TriMesh smooth_taubin(mesh::TriMesh mesh, const TaubinOptions& options = {});

}  // namespace ae::volume
