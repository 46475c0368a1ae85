// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/app/report.h"

#include <fmt/format.h>

#include "pipeline/app/print_outputs.h"
#include "pipeline/print/markers.h"

namespace ae::app {

nlohmann::json separation_report(const recipe::Recipe& recipe, const optics::LightSet& lights,
                                 const SeparationOutcome* outcome) {
  using nlohmann::json;
  json out;
  out["mode"] = recipe::name(recipe.separation.mode);
  const auto names = lights.light_names();
  json set = {{"set", lights.name}, {"label", lights.label}};
  for (std::size_t i = 0; i < names.size() && i < 3; ++i) set[optics::kSeparationPrimaries[i]] = names[i];
  out["lights"] = set;
  if (outcome == nullptr) return out;
  const optics::Separation& s = outcome->separation;
  const auto per_light = [](const std::array<double, 3>& v) {
    return json{{"red", v[0]}, {"green", v[1]}, {"blue", v[2]}};
  };
  out["model"] = {
      {"kind", optics::name(s.kind)},
      {"yule_nielsen_n", s.model.yule_nielsen_n},
      {"tvi_at_50", {{"c", s.model.tvi_at_50[0]}, {"m", s.model.tvi_at_50[1]}, {"y", s.model.tvi_at_50[2]}}}};
  out["pedestal"] = {{"c", s.pedestal[0]}, {"m", s.pedestal[1]}, {"y", s.pedestal[2]}};
  out["min_contrast"] = recipe.separation.min_contrast;
  out["max_pedestal"] = recipe.separation.max_pedestal;
  out["contrast"] = per_light(s.contrast);
  out["background"] = per_light(s.background);
  out["meets_request"] = s.meets_request();
  out["unreachable"] = {{"table", s.unreachable_entries},
                        {"needed_entries", s.unreachable_needed},
                        {"pixels", outcome->applied.unreachable_fraction()}};
  out["grid"] = s.grid;
  out["build_seconds"] = s.build_seconds;
  out["seconds"] = outcome->seconds;
  return out;
}

nlohmann::json make_report(const recipe::Recipe& recipe, const std::vector<LoadedLayer>& layers,
                           const camera::Camera& camera, const print::PageLayout& layout, const Verdicts& verdicts,
                           double seconds, const std::vector<std::string>& files,
                           const std::vector<std::string>& warnings, const nlohmann::json& separation) {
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
  if (recipe.page.markers)
    if (auto markers = print::margin_markers(recipe.page)) report["markers"] = print::markers_to_json(*markers);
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
  report["separation"] = separation;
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
