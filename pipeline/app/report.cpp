// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/app/report.h"

#include <fmt/format.h>

#include "pipeline/app/print_outputs.h"

namespace ae::app {

nlohmann::json make_report(const recipe::Recipe& recipe, const std::vector<LoadedLayer>& layers,
                           const camera::Camera& camera, const print::PageLayout& layout, const Verdicts& verdicts,
                           double seconds, const std::vector<std::string>& files,
                           const std::vector<std::string>& warnings) {
  using nlohmann::json;
  json report;
  report["format"] = "anatomical-edutainer-report/1";
  report["title"] = recipe.title;
  report["attribution"] = recipe.attribution;
  report["page"] = {{"width_mm", layout.width_mm},
                    {"height_mm", layout.height_mm},
                    {"width_px", layout.width_px},
                    {"height_px", layout.height_px},
                    {"dpi", recipe.page.dpi},
                    {"image_area_px", {layout.image_area_px.x, layout.image_area_px.y, layout.image_area_px.width, layout.image_area_px.height}}};
  report["camera"] = {{"projection", recipe.view.projection == camera::Projection::orthographic ? "orthographic" : "perspective"},
                      {"eye", camera.eye},
                      {"target", camera.target},
                      {"up", camera.up}};
  if (recipe.view.projection == camera::Projection::orthographic)
    report["camera"]["model_mm_per_pixel"] = camera.mm_per_pixel(layout.image_area_px.height);
  json layer_list = json::array();
  for (const LoadedLayer& layer : layers) {
    json meshes = json::array();
    for (std::size_t i = 0; i < layer.meshes.size(); ++i) {
      const mesh::MeshReport& r = layer.reports[i];
      meshes.push_back({{"source", layer.sources[i]},
                        {"vertices", r.vertices},
                        {"triangles", r.triangles},
                        {"closed", r.closed},
                        {"manifold", r.manifold},
                        {"oriented", r.oriented},
                        {"boundary_edges", r.boundary_edges},
                        {"nonmanifold_edges", r.nonmanifold_edges}});
    }
    layer_list.push_back({{"name", layer.recipe->name},
                          {"ink", optics::name(layer.recipe->ink)},
                          {"mask", mask_file(layer.recipe->name)},
                          {"triangles", layer.triangle_count()},
                          {"meshes", meshes}});
  }
  report["layers"] = layer_list;
  const optics::LightSet& lights = verdicts.lights;
  report["verification"] = {{"judged_by", recipe.verify.model == optics::InkModelKind::ideal ? "ideal" : "measured"},
                            {"lights",
                             {{"name", lights.name},
                              {"label", lights.label},
                              {"lights", lights.light_names()},
                              {"provenance", lights.provenance}}},
                            {"min_iou", recipe.verify.min_iou},
                            {"max_leak", recipe.verify.max_leak},
                            {"measured", optics::to_json(verdicts.measured)},
                            {"ideal", optics::to_json(verdicts.ideal)}};
  report["files"] = files;
  report["warnings"] = warnings;
  report["seconds"] = seconds;
  return report;
}

}  // namespace ae::app
