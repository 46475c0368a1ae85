// SPDX-License-Identifier: GPL-2.0-or-later
// Crack-free marching cubes. Every face of the grid is cut the same way from both cells that
// share it (ambiguous faces are decided by the bilinear saddle value, the asymptotic decider,
// computed from the face's four values in one canonical order), and each cell's surface is
// built by chaining those face segments into loops. So the surface is closed and edge-manifold
// wherever the solid does not reach the grid border, and the grid is padded by one voxel of
// "outside" so that it closes there too. Vertices sit on grid edges and are shared between
// cells (one vertex per cut edge), triangles are counter-clockwise seen from outside, where
// outside is the side of lower values for Solid::above and of higher values for Solid::below.
#pragma once

#include "pipeline/mesh/tri_mesh.h"
#include "pipeline/volume/volume.h"

namespace ae::volume {

enum class Solid {
  above,  // the solid is value >= iso (bone, tissue); normals point towards lower values
  below,  // the solid is value < iso (air); normals point towards higher values
};

struct IsosurfaceOptions {
  Solid solid = Solid::above;
  int threads = 0;  // most worker threads over z-slabs; 0 = parallel::worker_limit()
};

/// Extract the iso-surface of a scalar field.
/// @param[in] field    dims[0]*dims[1]*dims[2] values, x fastest; positions are
///                     origin_mm + index * spacing_mm (grid frame, mm)
/// @param[in] iso      the iso value, in the field's units
/// @param[in] options  which side is solid, thread count
/// @return a closed, manifold, consistently oriented mesh (#V cut edges, #F triangles) in the
///         grid frame; empty when nothing crosses iso. A vertex may lie within 1e-3 voxel of a
///         grid point (values equal to iso are nudged off it), never on it.
[[nodiscard]] mesh::TriMesh isosurface(const ScalarField& field, float iso, const IsosurfaceOptions& options = {});

/// The same on an int16 volume (e.g. CT in HU: bone = isosurface(ct, 300)).
[[nodiscard]] mesh::TriMesh isosurface(const Volume& volume, float iso, const IsosurfaceOptions& options = {});

struct MaskSurfaceOptions {
  int smoothing_passes = 1;  // passes of the 3x3x3 binomial filter ([1 2 1]/4 per axis) before iso 0.5
  int threads = 0;
};

/// The surface of a binary mask: the mask is padded by one voxel, smoothed (to avoid voxel
/// staircases) and cut at 0.5.
/// @param[in] mask     1 = inside, on a grid with spacing/origin in mm
/// @param[in] options  smoothing passes, threads
/// @return a closed, manifold mesh, outward oriented, in the mask's grid frame
[[nodiscard]] mesh::TriMesh isosurface(const Mask& mask, const MaskSurfaceOptions& options = {});

/// The 3x3x3 binomial smoothing used above, on a float field (clamped at the border).
/// @param[in,out] field  smoothed in place, `passes` times
void smooth_binomial(ScalarField& field, int passes, int threads = 0);

}  // namespace ae::volume
