// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/app/print2d.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <functional>
#include <opencv2/core.hpp>

#include "common/parallel/parallel_for.h"
#include "pipeline/app/layer_loader.h"
#include "pipeline/app/report.h"
#include "pipeline/print/output_set.h"
#include "pipeline/print/write_cmyk_pdf.h"
#include "pipeline/print/write_png.h"
#include "pipeline/render/brighten.h"
#include "pipeline/render/composite.h"
#include "pipeline/render/render_layers.h"
#include "pipeline/camera/camera.h"
#include "optics/ink_model.h"
#include "optics/light.h"

namespace ae::app {
namespace {

constexpr const char* kPreviewLights[3][2] = {{"red", "red-led"}, {"green", "green-led"}, {"blue", "blue-led"}};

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

print::Legend make_legend(const recipe::Recipe& recipe, const camera::Camera& camera, const print::PageLayout& layout) {
  print::Legend legend;
  legend.title = recipe.title;
  legend.attribution = recipe.attribution;
  for (const recipe::LayerRecipe& layer : recipe.layers) {
    const auto c = optics::process_components(layer.ink);
    legend.entries.push_back({light_words(layer.ink), layer.name, c});  // the legend adds the ink name
  }
  legend.notes = recipe.warnings;
  if (recipe.view.projection == camera::Projection::orthographic) {
    const double model_mm_per_px = camera.mm_per_pixel(layout.image_area_px.height);
    const double page_mm_per_px = 25.4 / double(recipe.page.dpi);
    legend.mm_per_pixel_of_model = model_mm_per_px / page_mm_per_px;  // model mm per page mm
  }
  return legend;
}

}  // namespace

Result<Print2dResult> run_print2d(const recipe::Recipe& recipe, const std::filesystem::path& out_dir,
                                  Progress& progress) {
  const auto started = std::chrono::steady_clock::now();
  for (const std::string& w : recipe.warnings) progress.warn(w);

  auto layout = print::layout_page(recipe.page);
  if (!layout) return layout.error().context("failed to lay out the page");
  // Context creation, shader compilation and the first page-sized buffers cost about a second;
  // they overlap with mesh loading instead of adding to it.
  const render::GlWarmUp warm_up =  // waits on every return path, the early errors too
      recipe.render.backend == render::RenderOptions::Backend::gl
          ? render::warm_up_gl_async(layout->image_area_px.width, layout->image_area_px.height, recipe.render.supersample)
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
    if (!render::brighten_in_place(image, recipe.brighten))
      return fail(fmt::format("failed to brighten layer \"{}\": its rendered image is empty", recipe.layers[i].name));
    inked.push_back({&image.density, recipe.layers[i].ink});  // density now holds the ink coverage
  }
  cv::Mat cmy(layout->height_px, layout->width_px, CV_32FC3, cv::Scalar::all(0));  // margins are bare paper
  if (!render::composite_cmy_into(inked, cmy(area))) return fail("failed to composite the layers: their images disagree");
  std::vector<cv::Mat> masks;
  for (const render::LayerImage& image : *rendered) masks.push_back(place_on_page(image.mask, *layout, cv::Scalar::all(0)));
  inked.clear();
  rendered->clear();  // page-sized float images: release them before verification allocates more
  progress.end();

  progress.begin("verifying under simulated light and writing outputs");
  std::vector<optics::LayerSpec> specs;
  for (std::size_t i = 0; i < masks.size(); ++i) specs.push_back({recipe.layers[i].name, recipe.layers[i].ink, masks[i]});
  const optics::Thresholds thresholds{recipe.verify.min_iou, recipe.verify.max_leak};
  auto prepared = prepare_verification(cmy, specs);
  if (!prepared) return prepared.error().context("failed to verify the print");

  auto outputs = print::OutputSet::open(out_dir);
  if (!outputs) return outputs.error();
  std::vector<std::string> files;
  const auto stage = [&](const std::string& name) {
    files.push_back(name);
    return outputs->stage(name);
  };
  const print::Legend legend = make_legend(recipe, *camera, *layout);
  // The three verifications and the outputs only read the page: they share both cores, longest
  // first. The verifications' single-threaded parts would otherwise leave a core idle.
  Verdicts verdicts;
  std::vector<std::function<Status()>> tasks;
  for (auto& job : verification_jobs(*prepared, thresholds, verdicts))
    tasks.emplace_back([job = std::move(job)] { return job().context("failed to verify the print"); });
  tasks.emplace_back([&, path = stage("print.pdf")] {
    return print::write_cmyk_pdf(path, cmy, *layout, recipe.page, legend).context("failed to write print.pdf");
  });
  // PNGs are made row by row from the page's ink amounts: no page-sized RGB copies.
  tasks.emplace_back([&, path = stage("print.png")] {
    return print::write_png_rows(path, cmy.cols, cmy.rows, 3, recipe.page.dpi, [&](int y, std::uint8_t* row) {
             render::cmy_row_to_rgb8(cmy.ptr<cv::Vec3f>(y), cmy.cols, row);
           }).context("failed to write print.png");
  });
  for (const auto& [primary, light_name] : kPreviewLights) {
    const std::string name = fmt::format("preview-{}.png", primary);
    tasks.emplace_back([&, name, light_name = std::string(light_name), path = stage(name)]() -> Status {
      auto light = optics::light_by_name(light_name);
      if (!light) return light.error();
      const optics::PreviewPainter painter(*light, optics::InkModelKind::measured);  // cmy was checked by prepare_print
      return print::write_png_rows(path, cmy.cols, cmy.rows, 3, recipe.page.dpi, [&](int y, std::uint8_t* row) {
               painter.paint_row(cmy.ptr<cv::Vec3f>(y), cmy.cols, row);
             }).context("failed to write " + name);
    });
  }
  for (std::size_t i = 0; i < masks.size(); ++i) {
    const std::string name = fmt::format("mask-{}.png", recipe.layers[i].name);
    tasks.emplace_back([&, i, name, path = stage(name)] {
      return print::write_png_gray(path, masks[i]).context("failed to write " + name);
    });
  }
  if (Status s = parallel::run_tasks(tasks, 2); !s) return s.error();
  Print2dResult result;
  result.out_dir = out_dir;
  result.verdict = verdicts.judged(recipe.verify.model);
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  const nlohmann::json report = make_report(recipe, *layers, *camera, *layout, verdicts, result.seconds);
  AE_TRY(write_text_file(stage("report.json"), report.dump(2) + "\n"), "failed to write report.json");
  AE_TRY(outputs->commit(), "failed to publish the outputs in " + out_dir.string());
  progress.end();
  result.files = files;
  return result;
}

}  // namespace ae::app
