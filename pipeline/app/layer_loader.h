// SPDX-License-Identifier: GPL-2.0-or-later
// Turns a recipe's layers into meshes: mesh files and globs through pipeline/mesh, InVesalius
// projects through pipeline/volume (a stored surface, an isosurface of the CT at a threshold, or
// the airways, optionally filtered by connected pieces: volume_source.h).
// Every mesh is welded, cleaned, checked and, if the recipe asks, decimated.
#pragma once

#include <string>
#include <vector>

#include "firmware_iface/core/result.h"
#include "pipeline/app/progress.h"
#include "pipeline/mesh/check.h"
#include "pipeline/mesh/tri_mesh.h"
#include "pipeline/recipe/recipe.h"

namespace ae::app {

struct LoadedLayer {
  const recipe::LayerRecipe* recipe = nullptr;
  std::vector<mesh::TriMesh> meshes;
  std::vector<mesh::MeshReport> reports;   // one per mesh, after cleaning and decimation
  std::vector<std::string> sources;        // file names (or "Cranium.inv3#surface_0", "#226HU", "#airways")
  [[nodiscard]] std::size_t triangle_count() const;
};

/// Load every layer of the recipe.
/// @return one LoadedLayer per recipe layer, in order, or the first error with the layer's name
[[nodiscard]] Result<std::vector<LoadedLayer>> load_layers(const recipe::Recipe& recipe, Progress& progress);

}  // namespace ae::app
