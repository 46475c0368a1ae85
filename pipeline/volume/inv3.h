// SPDX-License-Identifier: GPL-2.0-or-later
// Reader for InVesalius 3 project files (.inv3): a gzip-compressed tar holding one folder with
//   main.plist       name, modality, matrix {dtype int16, filename, shape [z, y, x]},
//                    spacing [x, y, z] mm, surfaces {"0": "surface_0.plist", ...}, masks
//   matrix.dat       raw little-endian int16 voxels, x fastest (shape z, y, x in numpy order)
//   surface_N.plist  name, colour [r, g, b] in 0..1, polydata = "surface_N.vtp"
//   surface_N.vtp    VTK XML PolyData (zlib + base64), in InVesalius' own frame (patient_frame.h)
// The whole archive is read into memory (about 45 MB inflated for the Debian example).
#pragma once

#include <array>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "firmware_iface/core/result.h"
#include "pipeline/volume/volume.h"

namespace ae::volume {

struct Inv3Project {
  Volume ct;                                       // origin 0; see patient_frame.h for the axes
  std::vector<std::string> surface_names;          // "Superfície 1", ... in index order
  std::vector<std::array<double, 3>> surface_colours;  // rgb 0..1, as saved by InVesalius
  std::vector<std::string> surface_vtp;            // raw VTP XML of each surface, same order
  std::string name, modality;                      // "ProMED CT 0051", "CT"
};

/// Read a whole .inv3 project from memory.
/// @param[in] gz     the file's bytes (gzip tar)
/// @param[in] label  name for error messages (usually the path)
/// @return the project, or an error naming `label` and the member ("failed to read Cranium.inv3:
///         member "tmp/matrix.dat": expected 14155776 bytes for shape [108, 256, 256] int16, found 100")
[[nodiscard]] Result<Inv3Project> read_inv3_buffer(std::string_view gz, const std::string& label);

/// Read a .inv3 project file (see read_inv3_buffer).
/// @param[in] file  path of the .inv3 file
[[nodiscard]] Result<Inv3Project> read_inv3(const std::filesystem::path& file);

}  // namespace ae::volume
