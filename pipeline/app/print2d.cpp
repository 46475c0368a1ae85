// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/app/print2d.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <future>
#include <optional>
#include <set>

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include "common/parallel/parallel_for.h"
#include "optics/ink_model.h"
#include "optics/light_set.h"
#include "optics/separation.h"
#include "pipeline/app/layer_loader.h"
#include "pipeline/app/light_sets.h"
#include "pipeline/app/plan.h"
#include "pipeline/app/print_outputs.h"
#include "pipeline/app/report.h"
#include "pipeline/app/verification.h"
#include "pipeline/camera/camera.h"
#include "pipeline/print/markers.h"
#include "pipeline/print/output_set.h"
#include "pipeline/print/write_cmyk_pdf.h"
#include "pipeline/render/brighten.h"
#include "pipeline/render/composite.h"
#include "pipeline/render/render_layers.h"

namespace ae::app {
namespace {

// The image area's pixels placed into a white page.
cv::Mat place_on_page(const cv::Mat& area_image, const print::PageLayout& layout, const cv::Scalar& background) {
  cv::Mat page(layout.height_px, layout.width_px, area_image.type(), background);
  area_image.copyTo(page(layout.image_area_px));
  return page;
}

std::string light_words(optics::Ink ink) {
  switch (ink) {
    case optics::Ink::cyan: return "red light or red filter";
    case optics::Ink::magenta: return "green light or green filter";
    case optics::Ink::yellow: return "blue light or blue filter";
    case optics::Ink::blue: return "red and green light (both)";
    case optics::Ink::red: return "green and blue light (both)";
    case optics::Ink::green: return "red and blue light (both)";
  }
  return "";
}

// The lights the print is made for (the recipe's `lights`): the separation is computed for them
// and the verdict is judged under them.
Result<optics::LightSet> print_light_set(const recipe::Recipe& recipe) {
  return resolve_light_set(recipe.lights, LightSources{recipe.base_dir, std::nullopt, std::nullopt});
}

// The legend without its scale, which needs the camera.
print::Legend make_legend(const recipe::Recipe& recipe, const optics::LightSet& lights) {
  print::Legend legend;
  legend.title = recipe.title;
  legend.attribution = recipe.attribution;
  for (const recipe::LayerRecipe& layer : recipe.layers) {
    const auto c = optics::process_components(layer.ink);
    legend.entries.push_back({light_words(layer.ink), layer.name, c});  // the legend adds the ink name
  }
  legend.notes = recipe.warnings;
  // A compensated sheet holds only for the lights it was computed for.
  if (recipe.separation.mode == recipe::SeparationMode::compensated)
    legend.notes.insert(legend.notes.begin(), print::made_for_note(lights.label));
  return legend;
}

// Cross-talk compensation of the image area in place (optics/separation.h), for the print's
// lights and the printed sheet's model (FOGRA39 dot gain). Shortfalls are warnings, not errors:
// the report says by how much.
Result<SeparationOutcome> compensate(const recipe::Recipe& recipe, const optics::LightSet& lights, cv::Mat area,
                                     WarningLog& progress) {
  const auto started = std::chrono::steady_clock::now();
  constexpr int kGrid = 33;
  auto use = optics::coverage_use(area, kGrid);
  if (!use) return use.error().context("failed to separate the print");
  optics::SeparationOptions options = recipe::separation_options(recipe.separation);
  options.grid = kGrid;
  auto separation =
      optics::build_separation(lights, optics::InkModelKind::measured, optics::sheet_model(lights), options, &*use);
  if (!separation) return separation.error().context("failed to separate the print");
  auto applied = optics::apply_separation(*separation, area);
  if (!applied) return applied.error().context("failed to separate the print");
  SeparationOutcome out{std::move(separation).value(), *applied, 0.0};
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  const optics::Separation& s = out.separation;
  if (!s.meets_request())
    progress.warn(
        fmt::format("the compensated separation for {} reaches contrast {:.2f} / {:.2f} / {:.2f} under {} / "
                    "{} / {}, short of the {:.2f} asked (max_pedestal {}); see report.json",
                    lights.name, s.contrast[0], s.contrast[1], s.contrast[2], s.lights[0], s.lights[1], s.lights[2],
                    recipe.separation.min_contrast, recipe.separation.max_pedestal));
  if (out.applied.unreachable_pixels > 0)
    progress.warn(fmt::format("{:.2f} % of the image's pixels could not be compensated exactly for {}",
                              100.0 * out.applied.unreachable_fraction(), lights.name));
  return out;
}

// Model mm per page mm of an orthographic view, 0 for a perspective one (no single scale).
double model_scale(const recipe::Recipe& recipe, const camera::Camera& camera, const print::PageLayout& layout) {
  if (recipe.view.projection != camera::Projection::orthographic) return 0;
  const double model_mm_per_px = camera.mm_per_pixel(layout.image_area_px.height);
  const double page_mm_per_px = 25.4 / double(recipe.page.dpi);
  return model_mm_per_px / page_mm_per_px;
}

bool finite(const camera::Vec3d& v) { return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]); }

Status check_view(const camera::ViewSpec& view) {
  const auto bad = [](const std::string& what) {
    return fail(ErrorKind::invalid_input, "failed to check the view: " + what + " is not a finite number");
  };
  if (!std::isfinite(view.azimuth_deg)) return bad("azimuth");
  if (!std::isfinite(view.elevation_deg)) return bad("elevation");
  if (!std::isfinite(view.roll_deg)) return bad("roll");
  if (!std::isfinite(view.fit_margin)) return bad("fit_margin");
  if (!std::isfinite(view.fov_deg)) return bad("fov");
  for (const auto& [what, v] : {std::pair{"view_direction", view.view_direction}, std::pair{"up", view.up}})
    if (v && !(std::isfinite((*v)[0]) && std::isfinite((*v)[1]) && std::isfinite((*v)[2]))) return bad(what);
  return ok();
}

// A layer's name becomes a file name (mask-NAME.png) and a report key.
Status check_layer_name(const std::string& name) {
  const auto bad = [&](const char* why) {
    return fail(ErrorKind::invalid_input, fmt::format("failed to check layer \"{}\": its name {}", name, why));
  };
  if (name.empty()) return fail(ErrorKind::invalid_input, "failed to check the layers: a layer has no name");
  if (name.front() == '.') return bad("starts with a dot");
  for (const char c : name) {
    if (c == '/' || c == '\\') return bad("holds a slash");
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) return bad("holds a control character");
  }
  return ok();
}

}  // namespace

Result<PrintPlan> check_print_plan(const recipe::Recipe& recipe) {
  auto layout = print::layout_page(recipe.page);
  if (!layout) return fail(ErrorKind::invalid_input, layout.error().context("failed to lay out the page").message());
  if (recipe.layers.empty()) return fail(ErrorKind::invalid_input, "failed to check the layers: the recipe has none");
  std::set<std::string> names;
  for (const recipe::LayerRecipe& layer : recipe.layers) {
    AE_TRY(check_layer_name(layer.name), "failed to check the recipe");
    if (!names.insert(layer.name).second)
      return fail(ErrorKind::invalid_input,
                  fmt::format("failed to check the recipe: layer \"{}\" given twice", layer.name));
    const auto c = optics::process_components(layer.ink);
    if (c[0] + c[1] + c[2] <= 0)
      return fail(ErrorKind::invalid_input,
                  fmt::format("failed to check the recipe: layer \"{}\" has no ink", layer.name));
  }
  const optics::Thresholds thresholds{recipe.verify.min_iou, recipe.verify.max_leak};
  for (const double t : {thresholds.min_iou, thresholds.max_leak})
    if (!std::isfinite(t) || t < 0 || t > 1)
      return fail(ErrorKind::invalid_input,
                  fmt::format("failed to check the recipe: verify thresholds must be numbers in "
                              "[0, 1], got min_iou {} and max_leak {}",
                              thresholds.min_iou, thresholds.max_leak));
  AE_TRY(check_view(recipe.view), "failed to check the recipe");
  if (recipe.page.markers) AE_TRY(print::margin_markers(recipe.page), "failed to check the recipe");
  auto lights = print_light_set(recipe);
  if (!lights) return lights.error().context("failed to check the recipe");
  // The scale bar needs the camera, so it is checked with a stand-in scale; it shrinks to fit.
  print::Legend legend = make_legend(recipe, *lights);
  if (recipe.view.projection == camera::Projection::orthographic) legend.mm_per_pixel_of_model = 1;
  AE_TRY(print::check_legend_fits(*layout, recipe.page, legend), "failed to check the recipe");
  return PrintPlan{*layout, std::move(lights).value()};
}

Result<Print2dResult> run_print2d(const recipe::Recipe& requested, const std::filesystem::path& out_dir,
                                  Progress& user_progress) {
  recipe::Recipe recipe = requested;  // ink = "auto" layers get their ink below, before rendering
  const auto started = std::chrono::steady_clock::now();
  // What can be checked before the work starts is checked first: a bad recipe fails in
  // milliseconds with exit 2, not after rendering.
  auto plan = check_print_plan(recipe);
  if (!plan) return plan.error();
  const print::PageLayout* layout = &plan->layout;
  const optics::LightSet* lights = &plan->lights;
  WarningLog progress(user_progress);  // every warning printed also goes into the report
  for (const std::string& w : recipe.warnings) progress.warn(w);

  // Context creation, shader compilation and the first page-sized buffers cost about a second;
  // they overlap with mesh loading instead of adding to it.
  const render::GlWarmUp warm_up =  // waits on every return path, the early errors too
      recipe.render.backend == render::RenderOptions::Backend::gl
          ? render::warm_up_gl_async(layout->image_area_px.width, layout->image_area_px.height,
                                     recipe.render.supersample)
          : render::GlWarmUp{};

  auto layers = load_layers(recipe, progress);
  if (!layers) return layers.error();

  mesh::Box3 box;
  std::vector<std::vector<const mesh::TriMesh*>> geometry;
  for (const LoadedLayer& layer : *layers) {
    geometry.emplace_back();
    for (const mesh::TriMesh& m : layer.meshes) {
      box.add(mesh::bounds(m));
      geometry.back().push_back(&m);
    }
  }
  const cv::Rect area = layout->image_area_px;
  auto camera = camera::fit_camera(recipe.view, box, double(area.width) / double(area.height));
  if (!camera) return camera.error().context("failed to place the camera");
  if (!finite(camera->eye) || !finite(camera->target) || !finite(camera->up) ||
      !std::isfinite(camera->ortho_half_height) || !std::isfinite(camera->near) || !std::isfinite(camera->far))
    return fail(ErrorKind::invalid_input,
                "failed to place the camera: it is not finite (check the view's numbers and the "
                "meshes' coordinates)");

  std::optional<InkChoice> ink_choice;
  if (std::any_of(recipe.layers.begin(), recipe.layers.end(),
                  [](const recipe::LayerRecipe& l) { return l.ink_auto; })) {
    auto choice = choose_inks(recipe, *layers, *camera, area.size(), *lights, progress);
    if (!choice) return choice.error();
    for (std::size_t i = 0; i < recipe.layers.size(); ++i) recipe.layers[i].ink = choice->best.assignment.ink_of[i];
    ink_choice = std::move(choice).value();
  }

  progress.begin(fmt::format("rendering {} layers at {} x {}", geometry.size(), area.width, area.height));
  render::RenderOptions options = recipe.render;
  options.width = area.width;
  options.height = area.height;
  auto rendered = render::render_layers(geometry, *camera, options);
  if (!rendered) return rendered.error().context("failed to render");
  progress.end();

  // The renderer's page-sized buffers go back to the heap now, for what follows to reuse: fresh
  // memory costs its page faults, reused memory does not.
  render::release_render_buffers();

  progress.begin("compositing");
  std::vector<render::InkedCoverage> inked;
  for (std::size_t i = 0; i < rendered->size(); ++i) {
    render::LayerImage& image = (*rendered)[i];
    AE_TRY(render::brighten_in_place(image, recipe.brighten),
           fmt::format("failed to ink layer \"{}\"", recipe.layers[i].name));
    inked.push_back({&image.density, recipe.layers[i].ink});  // density now holds the ink coverage
  }
  auto composited =
      render::composite_cmy_page(inked, {layout->width_px, layout->height_px}, area);  // margins: bare paper
  if (!composited) return composited.error().context("failed to make the page");
  cv::Mat cmy = *composited;
  std::optional<SeparationOutcome> separation;
  if (recipe.separation.mode == recipe::SeparationMode::compensated) {
    auto compensated = compensate(recipe, *lights, cmy(area), progress);  // margins stay bare paper
    if (!compensated) return compensated.error();
    separation = std::move(compensated).value();
  }
  PrintedPage page;
  page.layout = *layout;
  page.spec = recipe.page;
  page.legend = make_legend(recipe, *lights);
  page.legend.mm_per_pixel_of_model = model_scale(recipe, *camera, *layout);
  // Each layer's own coverage (8 bits), for the verifier's matched leak: on a compensated page the
  // printed inks no longer tell where a layer lies at which coverage.
  std::vector<cv::Mat> coverages;
  for (std::size_t i = 0; i < rendered->size(); ++i) {
    page.masks.push_back({recipe.layers[i].name, place_on_page((*rendered)[i].mask, *layout, cv::Scalar::all(0))});
    cv::Mat coverage8;
    (*rendered)[i].density.convertTo(coverage8, CV_8U, 255.0);
    coverages.push_back(place_on_page(coverage8, *layout, cv::Scalar::all(0)));
  }
  page.cmy = cmy;
  if (recipe.page.markers) {  // on the sheet only: the verdicts judge the page without them
    auto markers = print::margin_markers(recipe.page);
    if (!markers) return markers.error();
    page.cmy = cmy.clone();
    AE_TRY(print::draw_markers(page.cmy, *markers, recipe.page.dpi), "failed to make the page");
  }
  inked.clear();
  rendered->clear();  // page-sized float images: release them before verification allocates more
  progress.end();

  progress.begin("verifying under simulated light and writing outputs");
  std::vector<optics::LayerSpec> specs;
  for (std::size_t i = 0; i < page.masks.size(); ++i)
    specs.push_back({recipe.layers[i].name, recipe.layers[i].ink, page.masks[i].mask, coverages[i]});
  const optics::Thresholds thresholds{recipe.verify.min_iou, recipe.verify.max_leak};
  auto outputs = print::OutputSet::open(out_dir);
  if (!outputs) return outputs.error();
  const std::vector<print::OutputWriter<PrintedPage>> writers = print_writers(page);
  // The verifications and the outputs only read the page, so they share both cores: the
  // preparation and then the measured verdict on one, the PDF and print.png on the other until
  // the preparation is done, then the ideal verdict and the other files, whichever core is free.
  optics::PreparedPrint prepared;
  std::promise<bool> preparation;  // set once `prepared` is made (or could not be)
  std::shared_future<bool> prepared_ok = preparation.get_future().share();
  Verdicts verdicts;
  std::vector<std::function<Status()>> jobs = verification_jobs(prepared, *lights, thresholds, verdicts);
  std::vector<std::function<Status()>> tasks;
  tasks.emplace_back([&, measured = std::move(jobs[0])]() -> Status {
    Result<optics::PreparedPrint> made = fail("failed to prepare the verification");
    try {
      made = prepare_verification(cmy, specs, *lights);
    } catch (...) {
      preparation.set_value(false);  // never leave the other verdict waiting
      throw;
    }
    const bool ok_made = made.ok();
    if (ok_made) prepared = std::move(made).value();
    preparation.set_value(ok_made);
    if (!ok_made) return made.error().context("failed to verify the print");
    return measured().context("failed to verify the print");
  });
  std::vector<std::function<Status()>> writes = outputs->tasks_for(writers, page);
  constexpr std::size_t kBesidePreparation = 2;  // print.pdf and print.png take about as long
  for (std::size_t i = 0; i < writes.size() && i < kBesidePreparation; ++i) tasks.push_back(std::move(writes[i]));
  for (std::size_t j = 1; j < jobs.size(); ++j)
    tasks.emplace_back([&prepared_ok, job = std::move(jobs[j])]() -> Status {
      if (!prepared_ok.get()) return ok();  // the first task reports why
      return job().context("failed to verify the print");
    });
  for (std::size_t i = kBesidePreparation; i < writes.size(); ++i) tasks.push_back(std::move(writes[i]));
  if (Status s = parallel::run_tasks(tasks, 2); !s) return s.error();
  const std::vector<std::string> files = outputs->names();
  Print2dResult result;
  result.out_dir = out_dir;
  result.verdict = verdicts.judged(recipe.verify.model);
  result.judged_under = describe_judging(recipe.verify.model, *lights);
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  nlohmann::json report =
      make_report(recipe, *layers, *camera, *layout, verdicts, result.seconds, files, progress.warnings(),
                  separation_report(recipe, *lights, separation ? &*separation : nullptr));
  if (ink_choice) report["ink_choice"] = to_json(*ink_choice);
  AE_TRY(print::write_staged_file(outputs->stage("report.json"), report.dump(2) + "\n"), "failed to write report.json");
  AE_TRY(outputs->commit(), "failed to publish the outputs in " + out_dir.string());
  progress.end();
  result.files = files;
  result.files.push_back("report.json");
  return result;
}

}  // namespace ae::app
