// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/app/report.h"

#include <fmt/format.h>

#include <fstream>
#include <functional>

#include "common/parallel/parallel_for.h"
#include "optics/light.h"

namespace ae::app {

std::vector<std::string> judging_lights(optics::InkModelKind model) {
  if (model == optics::InkModelKind::ideal) return {"red", "green", "blue"};
  return {"red-led", "green-led", "blue-led"};
}

Result<optics::Verdict> verify_under(const cv::Mat& cmy, const std::vector<optics::LayerSpec>& layers,
                                     optics::InkModelKind model, const std::vector<std::string>& lights,
                                     const optics::Thresholds& thresholds) {
  auto light_map = optics::light_map(lights);
  if (!light_map) return light_map.error();
  return optics::verify_print(cmy, layers, *light_map, model, thresholds);
}

Result<optics::PreparedPrint> prepare_verification(const cv::Mat& cmy, const std::vector<optics::LayerSpec>& layers) {
  optics::VerifyOptions options;
  options.keep_revealed = false;  // only the figures go into the report
  return optics::prepare_print(cmy, layers, options);
}

std::vector<std::function<Status()>> verification_jobs(const optics::PreparedPrint& print,
                                                       const optics::Thresholds& thresholds, Verdicts& out) {
  struct Run { optics::Verdict* verdict; optics::InkModelKind model; std::vector<std::string> lights; };
  const Run runs[] = {
      {&out.ideal, optics::InkModelKind::ideal, judging_lights(optics::InkModelKind::ideal)},
      {&out.measured_led, optics::InkModelKind::measured, judging_lights(optics::InkModelKind::measured)},
      {&out.measured_gel, optics::InkModelKind::measured, {"red-gel", "green-gel", "blue-gel"}},
  };
  std::vector<std::function<Status()>> jobs;
  for (const Run& run : runs) {
    jobs.emplace_back([&print, thresholds, run]() -> Status {
      auto light_map = optics::light_map(run.lights);
      if (!light_map) return light_map.error();
      auto verdict = optics::verify_print(print, *light_map, run.model, thresholds);
      if (!verdict) return verdict.error();
      *run.verdict = std::move(verdict).value();
      return ok();
    });
  }
  return jobs;
}

Result<Verdicts> verify_all(const cv::Mat& cmy, const std::vector<optics::LayerSpec>& layers,
                            const optics::Thresholds& thresholds) {
  auto prepared = prepare_verification(cmy, layers);
  if (!prepared) return prepared.error();
  Verdicts out;
  // Two sets at a time: a set's reveals use every core, but its mask figures and SSIM run on
  // one, which leaves the other core to the next set.
  if (Status s = parallel::run_tasks(verification_jobs(*prepared, thresholds, out), 2); !s) return s.error();
  return out;
}

nlohmann::json make_report(const recipe::Recipe& recipe, const std::vector<LoadedLayer>& layers,
                           const camera::Camera& camera, const print::PageLayout& layout, const Verdicts& verdicts,
                           double seconds) {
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
                          {"mask", fmt::format("mask-{}.png", layer.recipe->name)},
                          {"triangles", layer.triangle_count()},
                          {"meshes", meshes}});
  }
  report["layers"] = layer_list;
  report["verification"] = {{"judged_by", recipe.verify.model == optics::InkModelKind::ideal ? "ideal" : "measured"},
                            {"min_iou", recipe.verify.min_iou},
                            {"max_leak", recipe.verify.max_leak},
                            {"ideal", optics::to_json(verdicts.ideal)},
                            {"measured", optics::to_json(verdicts.measured_led)},
                            {"measured_gels", optics::to_json(verdicts.measured_gel)}};
  report["warnings"] = recipe.warnings;
  report["seconds"] = seconds;
  return report;
}

Status write_text_file(const std::filesystem::path& file, const std::string& text) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  if (!out) return fail(fmt::format("failed to create \"{}\"", file.string()));
  out << text;
  out.flush();
  if (!out) return fail(fmt::format("failed to write \"{}\"", file.string()));
  return ok();
}

}  // namespace ae::app
