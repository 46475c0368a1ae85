// SPDX-License-Identifier: GPL-2.0-or-later
// A print layer from a CT project, in the patient frame: one of the project's stored surfaces,
// an isosurface of its CT at a threshold in HU, or its airways (airways.h); optionally with
// connected pieces filtered out (keep the largest, drop those cut by the scan's border, drop
// small ones, drop those lying outside the body, e.g. the scanner's head rest). Nothing here
// knows a particular project: the built-in example is configs/examples/head.toml.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include "firmware_iface/core/result.h"
#include "pipeline/mesh/tri_mesh.h"
#include "pipeline/volume/airways.h"
#include "pipeline/volume/inv3.h"
#include "pipeline/volume/volume.h"

namespace ae::volume {

/// Which connected pieces (triangles joined by shared vertices, after welding) of a surface to
/// keep. Applied in this order; the default keeps everything.
struct PieceFilter {
  std::optional<float> body_hu;   // drop pieces lying mostly (> 50 % of their vertices) farther
                                  // than 2 voxels from the body: the largest 6-connected region
                                  // of voxels >= body_hu (-400 drops a head rest, a table)
  bool drop_border = false;       // drop pieces with a vertex within half a voxel of the CT
                                  // box's outermost voxels (cut by the end of the scan)
  double min_volume_mm3 = 0.0;    // drop pieces enclosing less than this (|signed volume|)
  bool keep_largest = false;      // then keep only the piece with the largest surface area

  [[nodiscard]] bool active() const { return body_hu || drop_border || min_volume_mm3 > 0.0 || keep_largest; }
};

enum class SourceKind {
  stored_surface,  // surface_<surface>.vtp of the project (InVesalius' own segmentation)
  isosurface,      // where the CT crosses threshold_hu (inside: higher), closed at the box's border
  airways,         // extract_airways() with `airways`
};

struct VolumeSource {
  SourceKind kind = SourceKind::stored_surface;
  std::size_t surface = 0;        // stored_surface: index
  float threshold_hu = 0.0f;      // isosurface: HU, finite
  PieceFilter pieces;
  AirwayOptions airways;          // airways: the rule's thresholds and filters
  float weld_tolerance_mm = 1e-4f;
};

struct PieceReport {
  std::size_t found = 0;    // connected pieces before the filter
  std::size_t dropped = 0;  // pieces removed by it
};

/// The layer's surface: read or extracted, welded, filtered, moved to the patient frame
/// (patient_frame.h), cleaned (degenerate triangles) and made manifold for OpenMesh.
/// @param[in]  project  a read project (read_inv3)
/// @param[in]  source   what to take from it
/// @param[in]  name     the project's file name, for messages and the mesh's source
/// @param[out] pieces   if not null, what the piece filter did
/// @param[out] airway_report  if not null and source.kind is airways, the rule's figures
/// @return the mesh (mm, outward where closed), or an error naming the project and the step
///         ("failed to read Cranium.inv3:surface_7.vtp: the project has 2 surfaces",
///         "failed to extract an isosurface at 5000 HU from Cranium.inv3: no voxel reaches it")
[[nodiscard]] Result<mesh::TriMesh> load_volume_source(const Inv3Project& project, const VolumeSource& source,
                                                       const std::string& name, PieceReport* pieces = nullptr,
                                                       AirwayReport* airway_report = nullptr);

/// The piece filter on its own.
/// @param[in] mesh       welded surface (#V positions, #F triangles)
/// @param[in] filter     what to drop
/// @param[in] ct         the CT the surface belongs to (body mask, border, voxel size)
/// @param[in] scale, offset  voxel index = position * scale + offset, per axis, for the mesh's
///                       frame (grid frame: 1 / spacing, -origin / spacing)
/// @param[out] report    if not null, pieces found and dropped
/// @return the mesh with the same vertices and the kept triangles
[[nodiscard]] mesh::TriMesh filter_pieces(const mesh::TriMesh& mesh, const PieceFilter& filter, const Volume& ct,
                                          const std::array<double, 3>& scale, const std::array<double, 3>& offset,
                                          PieceReport* report = nullptr);

}  // namespace ae::volume
