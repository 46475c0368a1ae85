// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/app/papercraft.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <fmt/format.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "optics/ink_model.h"
#include "optics/light_set.h"
#include "optics/separation.h"
#include "pipeline/app/layer_loader.h"
#include "pipeline/app/light_sets.h"
#include "pipeline/app/print2d.h"
#include "pipeline/app/verification.h"
#include "pipeline/papercraft/net_check.h"
#include "pipeline/papercraft/net_obj.h"
#include "pipeline/papercraft/net_pdf.h"
#include "pipeline/papercraft/net_report.h"
#include "pipeline/papercraft/net_svg.h"
#include "pipeline/papercraft/pack.h"
#include "pipeline/papercraft/paper_mesh.h"
#include "pipeline/papercraft/texture.h"
#include "pipeline/papercraft/unfold.h"
#include "pipeline/print/output_set.h"
#include "pipeline/print/write_png.h"

namespace ae::app {
namespace {

using papercraft::Lighting;

const std::vector<std::string> kPrimaries = {"red", "green", "blue"};

double elapsed_s(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

nlohmann::json row_json(const papercraft::RevealRow& row) {
  nlohmann::json j{{"layer", row.layer},           {"ink", row.ink},
                   {"light", row.light},           {"primary", row.primary},
                   {"lighting", row.lighting},     {"background", row.background},
                   {"structure", row.structure},   {"threshold", row.threshold},
                   {"contrast", row.contrast},     {"iou", row.iou},
                   {"iou_single", row.iou_single}, {"revealed", row.revealed},
                   {"leak_ok", row.leak_ok},       {"leak_by_layer", row.leak_by_layer}};
  j["iou_wrapped"] = row.iou_wrapped < 0 ? nlohmann::json() : nlohmann::json(row.iou_wrapped);
  if (!std::isfinite(row.contrast)) j["contrast"] = nullptr;
  return j;
}

// A staged PNG of an 8-bit or float image.
Status write_rgb(print::OutputSet& out, const std::string& name, const cv::Mat& rgb) {
  return print::write_png_rgb(out.stage(name), rgb, 0).context("failed to write " + name);
}
Status write_gray(print::OutputSet& out, const std::string& name, const cv::Mat& gray) {
  return print::write_png_gray(out.stage(name), gray, 0).context("failed to write " + name);
}

Status check_papercraft_recipe(const recipe::Recipe& recipe) {
  AE_TRY(recipe::validate_settings(recipe), "failed to check the recipe");
  for (const recipe::LayerRecipe& layer : recipe.layers)
    if (layer.ink_auto)
      return fail(ErrorKind::invalid_input,
                  fmt::format("failed to check the recipe: layer \"{}\" has ink = \"auto\", which papercraft does "
                              "not choose yet: give its ink",
                              layer.name));
  return ok();
}

// The pixels of each page that faces cover, with `bleed_mm` around them (CV_8UC1 0 / 255).
cv::Mat face_region(const papercraft::Net& net, int page, cv::Size size, int dpi, double bleed_mm) {
  cv::Mat region(size, CV_8UC1, cv::Scalar(0));
  const double px_per_mm = dpi / 25.4;
  for (std::size_t f = 0; f < net.corners.size(); ++f) {
    if (net.pieces[std::size_t(net.face_piece[f])].page != page) continue;
    std::vector<cv::Point> poly;
    for (const papercraft::Vec2d& c : net.corners[f])
      poly.emplace_back(int(std::lround(c[0] * px_per_mm)), int(std::lround(c[1] * px_per_mm)));
    cv::fillConvexPoly(region, poly, cv::Scalar(255));
  }
  const int grow = int(std::ceil(bleed_mm * px_per_mm)) + 1;
  cv::dilate(region, region, cv::getStructuringElement(cv::MORPH_ELLIPSE, {2 * grow + 1, 2 * grow + 1}));
  return region;
}

// The texture compensated for the lights as print2d compensates its page (recipe `separation`):
// under each light only its structure differs from a light pedestal tint over the faces; the
// paper outside the faces (and their bleed) stays bare.
Status compensate_pages(const recipe::Recipe& recipe, const optics::LightSet& lights, const papercraft::Net& net,
                        papercraft::NetTextures& pages, double bleed_mm, WarningLog& progress) {
  optics::SeparationOptions options = recipe::separation_options(recipe.separation);
  options.grid = 33;
  auto separation =
      optics::build_separation(lights, optics::InkModelKind::measured, optics::sheet_model(lights), options, nullptr);
  if (!separation) return separation.error().context("failed to separate the texture");
  if (!separation->meets_request())
    progress.warn(
        fmt::format("the compensated separation for {} reaches contrast {:.2f} / {:.2f} / {:.2f}, short of "
                    "the {:.2f} asked",
                    lights.name, separation->contrast[0], separation->contrast[1], separation->contrast[2],
                    recipe.separation.min_contrast));
  for (std::size_t i = 0; i < pages.pages.size(); ++i) {
    cv::Mat& page = pages.pages[i];
    if (page.empty()) continue;
    auto applied = optics::apply_separation(*separation, page);
    if (!applied) return applied.error().context(fmt::format("failed to separate page {}", i + 1));
    const cv::Mat outside = ~face_region(net, int(i) + 1, page.size(), pages.dpi, bleed_mm);
    page.setTo(cv::Scalar::all(0), outside);
  }
  return ok();
}

}  // namespace

std::string projected_mask_file(const std::string& layer) { return "mask-" + layer + ".png"; }
std::string wrapped_mask_file(const std::string& layer) { return "wrapped-" + layer + ".png"; }
std::string lit_render_file(Lighting lighting, const std::string& primary) {
  return (lighting == Lighting::internal ? "internal-" : "assembled-") + primary + ".png";
}

papercraft::Sheet papercraft_sheet(const recipe::PapercraftRecipe& paper) {
  papercraft::Sheet sheet;
  switch (paper.page) {
    case print::PaperSize::a4: sheet.width_mm = 210, sheet.height_mm = 297, sheet.name = "A4"; break;
    case print::PaperSize::a3: sheet.width_mm = 297, sheet.height_mm = 420, sheet.name = "A3"; break;
    case print::PaperSize::letter: sheet.width_mm = 215.9, sheet.height_mm = 279.4, sheet.name = "Letter"; break;
  }
  sheet.margin_mm = paper.margin_mm;
  return sheet;
}

nlohmann::json to_json(const papercraft::RevealFigures& figures) {
  nlohmann::json rows = nlohmann::json::array();
  for (const papercraft::RevealRow& row : figures.rows) rows.push_back(row_json(row));
  return {{"pass", figures.pass},
          {"failures", figures.failures},
          {"thresholds", {{"min_iou", figures.thresholds.min_iou}, {"max_leak", figures.thresholds.max_leak}}},
          {"rows", rows}};
}

Result<PapercraftResult> run_papercraft(const recipe::Recipe& recipe, const std::filesystem::path& out_dir,
                                        Progress& user_progress) {
  const auto started = std::chrono::steady_clock::now();
  AE_TRY(check_papercraft_recipe(recipe), "failed to make the papercraft");
  // The same checks as a print (names usable as file names, inks, thresholds, the lights).
  auto plan = check_print_plan(recipe);
  if (!plan) return plan.error();
  const optics::LightSet& lights = plan->lights;
  WarningLog progress(user_progress);
  for (const std::string& w : recipe.warnings) progress.warn(w);
  const recipe::PapercraftRecipe& settings = recipe.papercraft;
  const papercraft::Sheet sheet = papercraft_sheet(settings);

  auto layers = load_layers(recipe, progress);
  if (!layers) return layers.error();
  std::vector<std::vector<const mesh::TriMesh*>> geometry;
  std::vector<optics::Ink> inks;
  for (const LoadedLayer& layer : *layers) {
    geometry.emplace_back();
    for (const mesh::TriMesh& m : layer.meshes) geometry.back().push_back(&m);
    inks.push_back(layer.recipe->ink);
  }

  progress.begin(fmt::format("paper mesh of {} triangles", settings.triangles));
  papercraft::PaperMeshOptions mesh_options;
  mesh_options.target_triangles = settings.triangles;
  mesh_options.offset_mm = settings.offset_mm;
  auto meshes = papercraft::make_paper_meshes(geometry, mesh_options);
  if (!meshes) return meshes.error().context("failed to make the paper mesh");
  progress.end();

  progress.begin("unfolding");
  papercraft::UnfoldOptions unfold_options;
  unfold_options.sheet = sheet;
  unfold_options.tab_mm = settings.tab_mm;
  unfold_options.single_piece = settings.single_piece;
  unfold_options.time_budget_s = settings.time_budget_s;
  unfold_options.seed = std::uint64_t(settings.seed);
  auto unfolded = papercraft::unfold(meshes->paper, unfold_options);
  if (!unfolded) return unfolded.error().context("failed to unfold the paper mesh");
  papercraft::Net net = std::move(unfolded).value();
  AE_TRY(papercraft::pack_pieces(net), "failed to pack the pieces onto pages");
  progress.end();

  progress.begin(fmt::format("texturing {} pages at {} dpi", net.pages, settings.dpi));
  papercraft::TextureOptions texture_options;
  texture_options.dpi = settings.dpi;
  texture_options.bleed_mm = settings.bleed_mm;
  texture_options.shading = recipe.render.shading;
  texture_options.brighten = recipe.brighten;
  auto texture = papercraft::texture_net(net, meshes->paper, meshes->wrapped, geometry, inks, texture_options);
  if (!texture) return texture.error().context("failed to texture the net");
  if (recipe.separation.mode == recipe::SeparationMode::compensated)
    AE_TRY(compensate_pages(recipe, lights, net, texture->print, settings.bleed_mm, progress),
           "failed to texture the net");
  progress.end();

  progress.begin("rendering the folded model");
  papercraft::PageTextures page_textures{texture->print.pages, texture->print.dpi, texture->layer_masks};
  papercraft::ViewOptions view_options;
  view_options.view = recipe.view;
  view_options.image_height = settings.render_height;
  auto view = papercraft::view_folded_model(meshes->paper, net, page_textures, meshes->wrapped, view_options);
  if (!view) return view.error();
  const optics::InkModelKind kind = recipe.verify.model;
  const optics::LightSet& judging = judging_set(kind, lights);
  const optics::ModelOptions model =
      kind == optics::InkModelKind::measured ? optics::sheet_model(lights) : optics::ModelOptions{};
  const papercraft::RevealThresholds thresholds{recipe.verify.min_iou, recipe.verify.max_leak};
  std::vector<papercraft::LitLayer> lit_layers;
  for (const recipe::LayerRecipe& layer : recipe.layers) lit_layers.push_back({layer.name, layer.ink});
  auto outputs = print::OutputSet::open(out_dir);
  if (!outputs) return outputs.error();
  PapercraftResult result;
  for (const Lighting lighting : {Lighting::external, Lighting::internal}) {
    papercraft::RevealInput input;
    input.lighting = lighting;
    input.silhouette = view->silhouette;
    input.layers = lit_layers;
    input.masks = view->masks;
    input.wrapped = view->wrapped;
    for (const std::string& primary : kPrimaries) {
      const auto light = judging.by_primary.find(primary);
      if (light == judging.by_primary.end()) continue;
      const cv::Mat l = papercraft::lit_luminance(*view, light->second, lighting, kind, model);
      AE_TRY(write_rgb(*outputs, lit_render_file(lighting, primary), papercraft::lit_rgb(l, light->second)),
             "failed to write the lit renders");
      input.luminance[primary] = l;
      input.light_names[primary] = light->second.name;
    }
    auto figures = papercraft::reveal_figures(input, thresholds);
    if (!figures) return figures.error();
    (lighting == Lighting::external ? result.external : result.internal) = std::move(figures).value();
  }
  auto assembled = papercraft::assembled_rgb(*view, kind, model);
  if (!assembled) return assembled.error();
  AE_TRY(write_rgb(*outputs, "assembled.png", *assembled), "failed to write the lit renders");
  AE_TRY(write_gray(*outputs, kSilhouetteFile, view->silhouette), "failed to write the lit renders");
  for (std::size_t i = 0; i < lit_layers.size(); ++i) {
    AE_TRY(write_gray(*outputs, projected_mask_file(lit_layers[i].name), view->masks[i]), "failed to write the masks");
    AE_TRY(write_gray(*outputs, wrapped_mask_file(lit_layers[i].name), view->wrapped[i]), "failed to write the masks");
  }
  progress.end();

  progress.begin("writing the net files");
  AE_TRY(print::write_staged_file(outputs->stage("paper.obj"), papercraft::paper_obj_text(meshes->paper)),
         "failed to write paper.obj");
  AE_TRY(print::write_staged_file(outputs->stage("net.obj"), papercraft::net_obj_text(net)), "failed to write net.obj");
  for (int page = 1; page <= net.pages; ++page) {
    auto svg = papercraft::net_svg_text(net, page, &texture->print);
    if (!svg) return svg.error().context(fmt::format("failed to write net-{}.svg", page));
    AE_TRY(print::write_staged_file(outputs->stage(fmt::format("net-{}.svg", page)), *svg),
           fmt::format("failed to write net-{}.svg", page));
  }
  auto pdf = papercraft::net_pdf_bytes(net, &texture->print);
  if (!pdf) return pdf.error().context("failed to write net.pdf");
  AE_TRY(print::write_staged_file(outputs->stage("net.pdf"), *pdf), "failed to write net.pdf");
  progress.end();

  // The net's own figures, measured by the independent checker on the Net in memory.
  const papercraft::NetCheck check = papercraft::check_net(meshes->paper, net);
  for (const std::string& problem : check.problems) progress.warn("net check: " + problem);
  papercraft::NetReport counts = papercraft::net_counts(net);
  counts.mesh = recipe.title;
  counts.tab_mm = settings.tab_mm;
  counts.tab_collisions = check.tab_collisions;
  counts.overlap_area_mm2 = check.overlap_area_mm2;
  counts.max_edge_length_error = check.max_edge_length_error;
  counts.flattened_triangles = texture->flattened_faces;
  result.out_dir = out_dir;
  result.files = outputs->names();
  result.files.push_back("report.json");
  result.revealed = result.external.pass && result.internal.pass;
  result.faces = int(meshes->paper.triangles.size());
  result.pieces = int(net.pieces.size());
  result.pages = net.pages;
  result.seconds = elapsed_s(started);
  counts.seconds = result.seconds;
  nlohmann::json report = papercraft::net_report_json(counts);
  report["title"] = recipe.title;
  report["separation"] = recipe::name(recipe.separation.mode);
  report["paper_mesh"] = {{"triangles", meshes->paper.triangles.size()},
                          {"offset_mm", settings.offset_mm},
                          {"min_angle_deg", meshes->min_angle_deg}};
  report["layers"] = nlohmann::json::array();
  for (const recipe::LayerRecipe& layer : recipe.layers)
    report["layers"].push_back({{"name", layer.name}, {"ink", optics::name(layer.ink)}});
  report["net_check"] = {{"topology_restored", check.topology_restored}, {"outside_page", check.outside_page},
                         {"missing_tabs", check.missing_tabs},           {"double_tabs", check.double_tabs},
                         {"label_mismatches", check.label_mismatches},   {"problems", check.problems}};
  nlohmann::json lit{{"model", optics::name(kind)},
                     {"lights", judging.name},
                     {"camera", camera::name(recipe.view.named)},
                     {"width", view->silhouette.cols},
                     {"height", view->silhouette.rows},
                     {"internal_model", "transmission = sqrt(reflectance relative to paper) per Neugebauer primary"},
                     {"external", to_json(result.external)},
                     {"internal", to_json(result.internal)},
                     {"pass", result.revealed}};
  report["lit_renders"] = lit;
  report["warnings"] = progress.warnings();
  report["files"] = result.files;
  AE_TRY(print::write_staged_file(outputs->stage("report.json"), report.dump(2) + "\n"), "failed to write report.json");
  AE_TRY(outputs->commit(), "failed to publish the outputs in " + out_dir.string());
  return result;
}

}  // namespace ae::app
