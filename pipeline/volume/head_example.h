// SPDX-License-Identifier: GPL-2.0-or-later
// The project's built-in example: the head CT of Debian's invesalius-examples package, as
// three layers in the patient frame: bone (cyan) and skin (magenta), which InVesalius
// extracted and saved in the project, and the airways (yellow), which we extract ourselves.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>

#include "firmware_iface/core/result.h"
#include "pipeline/mesh/check.h"
#include "pipeline/mesh/tri_mesh.h"
#include "pipeline/volume/airways.h"
#include "pipeline/volume/inv3.h"

namespace ae::volume {

/// Where Debian installs the example.
inline constexpr const char* kCraniumInv3 = "/usr/share/doc/invesalius-examples/examples/Cranium.inv3";

struct HeadExampleOptions {
  std::size_t bone_triangles = 120000;   // decimation budgets; 0 keeps the full mesh
  std::size_t skin_triangles = 80000;    // (bone 399,757 and skin 280,251 in the project)
  std::size_t airway_triangles = 30000;
  float weld_tolerance_mm = 1e-4f;
  bool drop_loose_parts = true;          // drop surface pieces lying mostly outside the head
                                         // (InVesalius' bone and skin include the head rest)
  AirwayOptions airways;
};

struct HeadExample {
  mesh::TriMesh bone, skin, airways;       // patient frame, mm, welded, outward
  mesh::MeshReport bone_check, skin_check, airways_check;  // check() of the returned meshes
  AirwayReport airway_stats;
  std::size_t bone_parts_dropped = 0;      // connected pieces removed by drop_loose_parts
  std::size_t skin_parts_dropped = 0;
  std::string attribution;                 // credit line to print with the example
};

/// One stored surface of a project as a print layer: welded, cleaned, made manifold, pieces
/// lying mostly outside the head dropped (when asked), in the patient frame.
/// @param[in] project  a read project (read_inv3)
/// @param[in] index    surface number (surface_<index>.vtp)
/// @param[in] name     file name for messages ("Cranium.inv3")
[[nodiscard]] Result<mesh::TriMesh> inv3_surface(const Inv3Project& project, std::size_t index, const std::string& name,
                                                 const HeadExampleOptions& options = {});

/// The airways of a project's CT as a print layer: extracted, welded, in the patient frame.
[[nodiscard]] Result<mesh::TriMesh> inv3_airways(const Inv3Project& project, const HeadExampleOptions& options = {},
                                                 AirwayReport* report = nullptr);

/// Load the example.
/// @param[in] inv3     path of Cranium.inv3 (kCraniumInv3) or another head CT project with a
///                     bone and a skin surface
/// @param[in] options  triangle budgets, weld tolerance, airway options
/// @return the three layers, or an error naming the file and the step. The bone is open where
///         the scan ends and both InVesalius surfaces have small loose pieces (fine for
///         rendering); the airways come out closed. The *_check fields report this.
[[nodiscard]] Result<HeadExample> load_head_example(const std::filesystem::path& inv3,
                                                    const HeadExampleOptions& options = {});

}  // namespace ae::volume
