// SPDX-License-Identifier: GPL-2.0-or-later
// `edutainer`: the print pipeline's command line. A thin shell over pipeline/app: parse flags,
// build a recipe, run the job, print what happened. Exceptions stop here.
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <cstdio>
#include <cstdlib>
#include <iostream>

#include "pipeline/app/print2d.h"
#include "pipeline/app/progress.h"
#include "pipeline/app/verify_dir.h"
#include "pipeline/cli/page_image_heap.h"
#include "pipeline/recipe/recipe.h"

namespace {

using namespace ae;

struct Print2dFlags {
  std::string recipe;
  std::string out;
  std::vector<std::string> layers;
  std::string view, projection, page, orientation, backend, title, attribution;
  std::optional<int> dpi;
  std::optional<double> margin_mm, decimate_ratio;
  bool crop_marks = false;
  bool strict = false;
  bool quiet = false;
};

// Flags given alongside a recipe override its values; without a recipe they are the recipe.
Result<recipe::Recipe> recipe_from_flags(const Print2dFlags& f) {
  recipe::Recipe recipe;
  if (!f.recipe.empty()) {
    auto parsed = recipe::read_recipe(f.recipe);
    if (!parsed) return parsed.error();
    recipe = std::move(parsed).value();
  } else {
    recipe.base_dir = std::filesystem::current_path();
  }
  for (const std::string& flag : f.layers) {
    auto layer = recipe::parse_layer_flag(flag);
    if (!layer) return layer.error();
    recipe.layers.push_back(std::move(layer).value());
  }
  if (!f.view.empty()) {
    const auto view = camera::parse_named_view(f.view);
    if (!view) return fail(fmt::format("--view \"{}\": unknown view (known: anterior, posterior, left, right, superior, inferior)", f.view));
    recipe.view.named = *view;
  }
  if (!f.projection.empty())
    recipe.view.projection = f.projection == "perspective" ? camera::Projection::perspective : camera::Projection::orthographic;
  if (!f.page.empty()) {
    const auto size = print::parse_paper_size(f.page);
    if (!size) return fail(fmt::format("--page \"{}\": unknown paper size (known: A4, A3, Letter)", f.page));
    recipe.page.size = *size;
  }
  if (!f.orientation.empty())
    recipe.page.orientation = f.orientation == "landscape" ? print::Orientation::landscape : print::Orientation::portrait;
  if (f.dpi) recipe.page.dpi = *f.dpi;
  if (f.margin_mm) recipe.page.margin_mm = *f.margin_mm;
  if (f.crop_marks) recipe.page.crop_marks = true;
  if (!f.backend.empty())
    recipe.render.backend = f.backend == "cpu" ? render::RenderOptions::Backend::cpu : render::RenderOptions::Backend::gl;
  if (!f.title.empty()) recipe.title = f.title;
  if (!f.attribution.empty()) recipe.attribution = f.attribution;
  if (f.decimate_ratio) recipe.decimate = mesh::DecimateTarget{std::nullopt, *f.decimate_ratio};
  // Flags bypass the recipe reader's range checks: the same ranges, checked once more here.
  AE_TRY(recipe::validate_settings(recipe), "invalid flags");
  if (f.recipe.empty() || !f.layers.empty()) {
    recipe.warnings.clear();
    AE_TRY(recipe::validate_recipe(recipe), "invalid layers");
  }
  return recipe;
}

void print_verdict(const optics::Verdict& verdict, std::string_view model) {
  std::printf("reveal check (%.*s model):\n", int(model.size()), model.data());
  for (const optics::LayerFigures& f : verdict.layers) {
    std::string leaks;
    for (const auto& [other, leak] : f.leak_by_layer) leaks += fmt::format(" {}={:.3f}", other, leak);
    std::printf("  %-12s under %-10s IoU %.3f  Dice %.3f  SSIM %.3f  leak:%s  %s\n", f.layer.c_str(), f.light.c_str(),
                f.iou, f.dice, f.ssim, leaks.empty() ? " none" : leaks.c_str(),
                f.revealed && f.leak_ok ? "ok" : "FAIL");
  }
  for (const std::string& failure : verdict.failures) std::printf("  failed: %s\n", failure.c_str());
}

int run_print2d(const Print2dFlags& flags) {
  auto recipe = recipe_from_flags(flags);
  if (!recipe) {
    std::fprintf(stderr, "edutainer print2d: %s\n", recipe.error().message().c_str());
    return 2;
  }
  app::StreamProgress progress(stderr, flags.quiet);
  auto result = app::run_print2d(*recipe, flags.out, progress);
  if (!result) {
    std::fprintf(stderr, "edutainer print2d: %s\n", result.error().message().c_str());
    return 1;
  }
  const std::filesystem::path dir = std::filesystem::absolute(result->out_dir);
  std::printf("wrote %zu files in %.2f s to %s\n", result->files.size(), result->seconds, dir.c_str());
  for (const std::string& file : result->files) std::printf("  %s\n", (dir / file).c_str());
  print_verdict(result->verdict, recipe->verify.model == optics::InkModelKind::ideal ? "ideal" : "measured");
  if (!result->verdict.pass) {
    std::printf("warning: the print does not pass its reveal check (see above and report.json)\n");
    if (flags.strict) return 3;
  }
  return 0;
}

int run_verify(const std::string& dir, const std::string& model, std::optional<double> min_iou,
               std::optional<double> max_leak) {
  app::VerifyOverrides overrides;
  if (model == "ideal") overrides.model = optics::InkModelKind::ideal;
  else if (model == "measured") overrides.model = optics::InkModelKind::measured;
  overrides.min_iou = min_iou;
  overrides.max_leak = max_leak;
  auto outcome = app::verify_print_dir(dir, overrides);
  if (!outcome) {
    std::fprintf(stderr, "edutainer verify: %s\n", outcome.error().message().c_str());
    return 2;
  }
  print_verdict(outcome->verdict, outcome->model == optics::InkModelKind::ideal ? "ideal" : "measured");
  if (!outcome->verdict.pass) {
    std::fprintf(stderr, "edutainer verify: %s does not pass: %zu problem(s)\n", dir.c_str(), outcome->verdict.failures.size());
    return 1;
  }
  std::printf("%s passes: every layer is revealed by its light and no other layer leaks beyond the budget\n", dir.c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  cli::prepare_heap_for_page_images();

  CLI::App cli{"Anatomical Edutainer: anatomical meshes to prints that reveal their structures under coloured light"};
  cli.require_subcommand(1);

  Print2dFlags p;
  auto* print2d = cli.add_subcommand("print2d", "Make a print-ready CMYK PDF, PNGs, filter previews, masks and a reveal report");
  print2d->add_option("recipe", p.recipe, "Recipe file (TOML); optional when --layer is given")->check(CLI::ExistingFile);
  print2d->add_option("--out", p.out, "Output folder (created; previous outputs are replaced only on success)")->required();
  print2d->add_option("--layer", p.layers, "NAME:INK:FILE[,FILE...] (files may be globs); repeatable");
  print2d->add_option("--view", p.view, "anterior | posterior | left | right | superior | inferior");
  print2d->add_option("--projection", p.projection, "orthographic | perspective")->check(CLI::IsMember({"orthographic", "perspective"}));
  print2d->add_option("--page", p.page, "A4 | A3 | Letter");
  print2d->add_option("--orientation", p.orientation, "portrait | landscape")->check(CLI::IsMember({"portrait", "landscape"}));
  print2d->add_option("--dpi", p.dpi, "Print resolution (72-1200)")->check(CLI::Range(72, 1200));
  print2d->add_option("--margin-mm", p.margin_mm, "Page margin in mm");
  print2d->add_flag("--crop-marks", p.crop_marks, "Add crop marks outside the trim box");
  print2d->add_option("--backend", p.backend, "gl (OSMesa) | cpu (reference rasteriser)")->check(CLI::IsMember({"gl", "cpu"}));
  print2d->add_option("--decimate-ratio", p.decimate_ratio, "Reduce every mesh to this fraction of its triangles")->check(CLI::Range(0.001, 1.0));
  print2d->add_option("--title", p.title, "Title printed in the legend");
  print2d->add_option("--attribution", p.attribution, "Data source credit printed in the legend");
  print2d->add_flag("--strict", p.strict, "Exit with status 3 when the reveal check fails");
  print2d->add_flag("--quiet,-q", p.quiet, "No progress output");

  std::string verify_dir, verify_model;
  std::optional<double> min_iou, max_leak;
  auto* verify = cli.add_subcommand("verify", "Recompute the reveal check of a print folder; non-zero exit when it fails");
  verify->add_option("dir", verify_dir, "A folder written by print2d")->required()->check(CLI::ExistingDirectory);
  verify->add_option("--model", verify_model, "ideal | measured (default: the report's)")->check(CLI::IsMember({"ideal", "measured"}));
  verify->add_option("--min-iou", min_iou, "Minimum IoU of each revealed layer against its mask")->check(CLI::Range(0.0, 1.0));
  verify->add_option("--max-leak", max_leak, "Largest allowed ghost of another layer")->check(CLI::Range(0.0, 1.0));

  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return cli.exit(e);
  }
  try {
    if (print2d->parsed()) {
      if (p.recipe.empty() && p.layers.empty()) {
        std::fprintf(stderr, "edutainer print2d: give a recipe file or at least one --layer NAME:INK:FILE\n");
        return 2;
      }
      return run_print2d(p);
    }
    if (verify->parsed()) return run_verify(verify_dir, verify_model, min_iou, max_leak);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "edutainer: unexpected error: %s\n", e.what());
    return 70;
  }
  return 2;
}
