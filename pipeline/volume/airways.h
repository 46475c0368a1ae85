// SPDX-License-Identifier: GPL-2.0-or-later
// The airways of a head CT: the air inside the head (nasal cavity, paranasal sinuses, pharynx,
// trachea where scanned), as a closed surface. The rule, step by step:
//   1. body  = voxels above `air_below_hu` (tissue and bone); keep its largest 6-connected
//              component, which drops the scanner table, head rest and blankets;
//   2. filled = the body with the holes of every axial slice filled (2D flood fill of the
//              non-body from the slice border), after an optional 2D closing of radius
//              `closing_radius_vox`; this closes the nostrils (which open downwards, through the
//              axial plane) and the airway where it leaves the scan at its lowest slice;
//   3. inside air = filled and not body, split into 6-connected components; the largest
//              (the nasal cavity and pharynx) is kept, with every other component of at least
//              `min_component_mm3` that comes within `attach_within_mm` of it (sinus cells
//              behind thin bony septa); this drops the mastoid air cells and middle ears,
//              which are air inside the head but no airway (optionally only the largest
//              `max_components` are kept);
//   4. surface = isosurface of the mask (its outermost voxels cleared, so that the cap where
//              the airway leaves the scan lies inside the scanned box), smoothed and cut at 0.5,
//              then Taubin smoothing (stays closed).
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "firmware_iface/core/result.h"
#include "pipeline/mesh/tri_mesh.h"
#include "pipeline/volume/volume.h"

namespace ae::volume {

struct AirwayOptions {
  float air_below_hu = -400.0f;        // air < this; tissue and bone >= this
  int closing_radius_vox = 0;          // 2D (axial) closing of the body before filling, in voxels
  double min_component_mm3 = 200.0;    // drop smaller inside-air pieces (noise, mastoid cells)
  double attach_within_mm = 6.0;       // keep pieces this close to the largest; < 0 keeps all
  int max_components = 0;              // keep only the largest N components; 0 = all that pass
  int mask_smoothing_passes = 1;       // binomial passes before the isosurface (isosurface.h)
  int taubin_iterations = 10;          // smooth_taubin.h; 0 = off
  int threads = 0;                     // most worker threads; 0 = parallel::worker_limit()
};

struct AirwayReport {
  std::size_t body_voxels = 0;           // largest tissue component
  std::size_t filled_voxels = 0;         // after slice-wise hole filling
  std::size_t inside_air_voxels = 0;     // before the size filter
  std::size_t airway_voxels = 0;         // kept
  std::size_t components_found = 0;      // inside-air components before the filter
  std::size_t components_dropped_far = 0;  // big enough but farther than attach_within_mm
  std::vector<double> component_mm3;     // kept components, largest first
  std::vector<std::array<double, 3>> component_centroid_mm;  // same order, grid frame
  double airway_mm3 = 0.0;               // kept voxels x voxel volume
};

/// The head (step 1): the largest 6-connected component of voxels >= tissue_hu.
/// @param[in] ct         CT volume in HU
/// @param[in] tissue_hu  threshold between air and tissue
/// @return the mask on the CT grid (all 0 when no voxel reaches the threshold)
[[nodiscard]] Mask head_mask(const Volume& ct, float tissue_hu = -400.0f);

/// The airway mask (steps 1-3).
/// @param[in]  ct       CT volume in HU
/// @param[in]  options  thresholds and filters
/// @param[out] report   if not null, voxel counts and volumes
/// @return the mask on the CT grid, or an error ("failed to find the airways: no tissue above
///         -400 HU", "... no air inside the head")
[[nodiscard]] Result<Mask> airway_mask(const Volume& ct, const AirwayOptions& options = {}, AirwayReport* report = nullptr);

/// The airway surface (steps 1-4), in the CT's grid frame (see patient_frame.h), mm.
/// @param[in]  ct       CT volume in HU
/// @param[in]  options  thresholds, filters and smoothing
/// @param[out] report   if not null, voxel counts and volumes
/// @return a closed, manifold, outward-oriented mesh, or the errors of airway_mask
[[nodiscard]] Result<mesh::TriMesh> extract_airways(const Volume& ct, const AirwayOptions& options = {},
                                                    AirwayReport* report = nullptr);

}  // namespace ae::volume
