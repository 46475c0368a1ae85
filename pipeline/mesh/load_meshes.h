// SPDX-License-Identifier: GPL-2.0-or-later
// Read, weld and clean many mesh files at once.
#pragma once

#include <filesystem>
#include <vector>

#include "firmware_iface/core/result.h"
#include "pipeline/mesh/tri_mesh.h"

namespace ae::mesh {

struct LoadOptions {
  bool weld = true;                  // merge coincident vertices (weld.h)
  float weld_tolerance_mm = 1e-5f;   // merge distance, mm
  bool remove_degenerate = true;     // drop zero-area triangles (remove_degenerate.h)
  unsigned threads = 0;              // most worker threads, 0 = parallel::worker_limit()
};

/// Read each file with read_mesh, then weld and clean it as the options say, in parallel
/// (common/parallel).
/// @param[in] files    mesh files (any format read_mesh accepts)
/// @param[in] options  post-processing and thread count
/// @return meshes in input order, or the error of the first failing file in input order
///         (e.g. `failed to read "Data/x.vtk": line 5: ...`)
[[nodiscard]] Result<std::vector<TriMesh>> load_meshes(const std::vector<std::filesystem::path>& files,
                                                       const LoadOptions& options = {});

}  // namespace ae::mesh
