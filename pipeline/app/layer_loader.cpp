// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/app/layer_loader.h"

#include <fmt/format.h>

#include <map>

#include "pipeline/mesh/decimate.h"
#include "pipeline/mesh/layer_files.h"
#include "pipeline/mesh/load_meshes.h"
#include "pipeline/volume/inv3.h"
#include "pipeline/volume/volume_source.h"

namespace ae::app {

std::size_t LoadedLayer::triangle_count() const {
  std::size_t n = 0;
  for (const mesh::TriMesh& m : meshes) n += m.triangles.size();
  return n;
}

namespace {

// Several layers usually come from one project (bone, skin and airways of one head): read the
// archive once.
class Inv3Cache {
 public:
  Result<const volume::Inv3Project*> get(const std::filesystem::path& file) {
    const std::string key = file.lexically_normal().string();
    if (auto it = projects_.find(key); it != projects_.end()) return &it->second;
    auto project = volume::read_inv3(file);
    if (!project) return project.error();
    return &projects_.emplace(key, std::move(project).value()).first->second;
  }

 private:
  std::map<std::string, volume::Inv3Project> projects_;
};

// The recipe's source as pipeline/volume's: the recipe stays free of the volume module's types.
volume::VolumeSource volume_source(const recipe::Inv3Source& source) {
  volume::VolumeSource v;
  if (source.surface) {
    v.kind = volume::SourceKind::stored_surface;
    v.surface = std::size_t(*source.surface);
  } else if (source.threshold_hu) {
    v.kind = volume::SourceKind::isosurface;
    v.threshold_hu = float(*source.threshold_hu);
  } else {
    v.kind = volume::SourceKind::airways;
  }
  if (source.body_hu) v.pieces.body_hu = float(*source.body_hu);
  v.pieces.drop_border = source.drop_border;
  v.pieces.min_volume_mm3 = source.min_volume_mm3;
  v.pieces.keep_largest = source.keep_largest;
  return v;
}

// "Cranium.inv3#surface_0", "Cranium.inv3#226HU", "Cranium.inv3#airways"
std::string source_name(const recipe::Inv3Source& source) {
  const std::string file = source.file.filename().string();
  if (source.surface) return fmt::format("{}#surface_{}", file, *source.surface);
  if (source.threshold_hu) return fmt::format("{}#{:g}HU", file, *source.threshold_hu);
  return file + "#" + source.extract.value_or("");
}

// Full resolution: the renderer is fast enough, and a print deserves every triangle; the
// recipe's decimate keys reduce them when asked.
Result<mesh::TriMesh> load_inv3_mesh(const recipe::Inv3Source& source, Inv3Cache& cache) {
  auto project = cache.get(source.file);
  if (!project) return project.error();
  return volume::load_volume_source(**project, volume_source(source), source.file.string());
}

}  // namespace

Result<std::vector<LoadedLayer>> load_layers(const recipe::Recipe& recipe, Progress& progress) {
  std::vector<LoadedLayer> layers;
  Inv3Cache inv3;
  for (const recipe::LayerRecipe& layer_recipe : recipe.layers) {
    const std::string context = fmt::format("failed to load layer \"{}\"", layer_recipe.name);
    progress.begin(fmt::format("loading {}", layer_recipe.name));
    LoadedLayer layer;
    layer.recipe = &layer_recipe;
    if (layer_recipe.inv3) {
      auto m = load_inv3_mesh(*layer_recipe.inv3, inv3);
      if (!m) return m.error().context(context);
      layer.meshes.push_back(std::move(m).value());
      layer.sources.push_back(source_name(*layer_recipe.inv3));
    } else {
      auto files = mesh::expand_layer_files(layer_recipe.files, recipe.base_dir);
      if (!files) return files.error().context(context);
      auto meshes = mesh::load_meshes(*files, mesh::LoadOptions{});
      if (!meshes) return meshes.error().context(context);
      layer.meshes = std::move(meshes).value();
      for (const auto& f : *files) layer.sources.push_back(f.string());
    }
    const auto& decimate = layer_recipe.decimate ? layer_recipe.decimate : recipe.decimate;
    for (std::size_t i = 0; i < layer.meshes.size(); ++i) {
      progress.update(double(i) / double(layer.meshes.size()));
      if (decimate) {
        auto reduced = mesh::decimate(layer.meshes[i], *decimate);
        if (!reduced) return reduced.error().context(fmt::format("{}: failed to decimate \"{}\"", context, layer.sources[i]));
        layer.meshes[i] = std::move(reduced).value();
      }
      layer.reports.push_back(mesh::check(layer.meshes[i]));
      if (!layer.reports.back().closed)
        progress.warn(fmt::format("layer \"{}\": \"{}\" is not closed ({}); it still prints, but its inside and outside are ambiguous",
                                  layer_recipe.name, layer.sources[i], mesh::describe(layer.reports.back())));
    }
    if (layer.triangle_count() == 0) return fail(fmt::format("{}: layer \"{}\" is empty: no triangles", context, layer_recipe.name));
    progress.end();
    layers.push_back(std::move(layer));
  }
  return layers;
}

}  // namespace ae::app
