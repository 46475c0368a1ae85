// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/cli/commands.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <ostream>

#include "common/exit_codes.h"
#include "optics/ink.h"
#include "pipeline/app/print2d.h"
#include "pipeline/app/verify_dir.h"
#include "pipeline/app/verify_light_log.h"
#include "pipeline/app/verify_papercraft.h"
#include "pipeline/camera/camera.h"
#include "pipeline/print/page.h"

#include "pipeline/app/light_sets.h"  // the lights a print is judged under

namespace ae::cli {

const std::vector<std::string>& view_choices() {
  static const std::vector<std::string> v = [] {
    std::vector<std::string> out;
    for (const auto view : {camera::NamedView::anterior, camera::NamedView::posterior, camera::NamedView::left,
                            camera::NamedView::right, camera::NamedView::superior, camera::NamedView::inferior})
      out.emplace_back(camera::name(view));
    return out;
  }();
  return v;
}

const std::vector<std::string>& projection_choices() {
  static const std::vector<std::string> v = {"orthographic", "perspective"};
  return v;
}

const std::vector<std::string>& page_choices() {
  static const std::vector<std::string> v = {"A4", "A3", "Letter"};
  return v;
}

const std::vector<std::string>& orientation_choices() {
  static const std::vector<std::string> v = {"portrait", "landscape"};
  return v;
}

const std::vector<std::string>& backend_choices() {
  static const std::vector<std::string> v = {"gl", "cpu"};
  return v;
}

const std::vector<std::string>& ink_choices() {
  static const std::vector<std::string> v = [] {
    std::vector<std::string> out;
    for (const auto ink : {optics::Ink::cyan, optics::Ink::magenta, optics::Ink::yellow, optics::Ink::blue,
                           optics::Ink::red, optics::Ink::green})
      out.emplace_back(optics::name(ink));
    return out;
  }();
  return v;
}

const std::vector<std::string>& model_choices() {
  static const std::vector<std::string> v = {"ideal", "measured"};
  return v;
}

std::string choices_text(const std::vector<std::string>& choices) {
  std::string out;
  for (const std::string& c : choices) out += (out.empty() ? "" : " | ") + c;
  return out;
}

namespace {

bool is_choice(const std::string& value, const std::vector<std::string>& choices) {
  return std::find(choices.begin(), choices.end(), value) != choices.end();
}

Error bad_choice(const char* flag, const std::string& value, const std::vector<std::string>& choices) {
  return fail(ErrorKind::invalid_input, fmt::format("{} \"{}\": not one of {}", flag, value, choices_text(choices)));
}

void print_verdict(std::ostream& out, const optics::Verdict& verdict, std::string_view judged_under) {
  out << fmt::format("reveal check ({}):\n", judged_under);
  for (const optics::LayerFigures& f : verdict.layers) {
    std::string leaks;
    for (const auto& [other, leak] : f.leak_by_layer) leaks += fmt::format(" {}={:.3f}", other, leak);
    out << fmt::format("  {:<12} under {:<10} IoU {:.3f}  Dice {:.3f}  SSIM {:.3f}  leak:{}  {}\n", f.layer, f.light,
                       f.iou, f.dice, f.ssim, leaks.empty() ? " none" : leaks, f.revealed && f.leak_ok ? "ok" : "FAIL");
  }
  for (const std::string& failure : verdict.failures) out << "  failed: " << failure << "\n";
}

// verify --light-log: one line per steady step, then the failing steps named.
int run_light_log_verify(const VerifyFlags& flags, const app::VerifyOverrides& overrides, std::ostream& out,
                         std::ostream& err) {
  app::LightLogCheck check;
  check.log = flags.light_log;
  if (!flags.lamp.empty()) check.lamp = flags.lamp;
  if (flags.step_tolerance) check.steps.tolerance = *flags.step_tolerance;
  if (flags.min_step_ms) check.steps.min_seconds = *flags.min_step_ms / 1000.0;
  if (!flags.schedule_check.empty()) {
    auto schedule = app::parse_schedule(flags.schedule_check);
    if (!schedule) {
      err << "edutainer verify: " << schedule.error().message() << "\n";
      return kExitUsage;
    }
    check.schedule = std::move(schedule).value();
  }
  auto outcome = app::verify_light_log(flags.dir, overrides, check);
  if (!outcome) {
    err << "edutainer verify: " << outcome.error().message() << "\n";
    return exit_code_for(outcome.error());
  }
  out << fmt::format("light log {} on {} ({}):\n", flags.light_log, flags.dir, outcome->judged_under);
  for (std::size_t i = 0; i < outcome->steps.size(); ++i) out << "  " << app::format_step(outcome->steps[i], i) << "\n";
  if (!outcome->pass) {
    for (const std::string& failure : outcome->failures) out << "  failed: " << failure << "\n";
    err << fmt::format("edutainer verify: {} under {} does not pass: {} problem(s)\n", flags.dir, flags.light_log,
                       outcome->failures.size());
    return kExitCheckFailed;
  }
  out << flags.dir << " passes under " << flags.light_log
      << ": every steady step reveals its structure and no other layer leaks beyond the budget\n";
  return kExitOk;
}

}  // namespace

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
    if (!view) return bad_choice("--view", f.view, view_choices());
    recipe.view.named = *view;
  }
  if (!f.projection.empty()) {
    if (!is_choice(f.projection, projection_choices())) return bad_choice("--projection", f.projection, projection_choices());
    recipe.view.projection = f.projection == "perspective" ? camera::Projection::perspective : camera::Projection::orthographic;
  }
  if (!f.page.empty()) {
    const auto size = print::parse_paper_size(f.page);
    if (!size) return bad_choice("--page", f.page, page_choices());
    recipe.page.size = *size;
  }
  if (!f.orientation.empty()) {
    if (!is_choice(f.orientation, orientation_choices())) return bad_choice("--orientation", f.orientation, orientation_choices());
    recipe.page.orientation = f.orientation == "landscape" ? print::Orientation::landscape : print::Orientation::portrait;
  }
  if (f.dpi) recipe.page.dpi = *f.dpi;
  if (f.margin_mm) recipe.page.margin_mm = *f.margin_mm;
  if (f.crop_marks) recipe.page.crop_marks = true;
  if (f.markers) recipe.page.markers = true;
  if (!f.backend.empty()) {
    if (!is_choice(f.backend, backend_choices())) return bad_choice("--backend", f.backend, backend_choices());
    recipe.render.backend = f.backend == "cpu" ? render::RenderOptions::Backend::cpu : render::RenderOptions::Backend::gl;
  }
  if (!f.lights.empty()) {
    // A file on the command line is relative to the working folder, not to the recipe's.
    const auto kind = app::light_spec_kind(f.lights);
    const bool file = kind == app::LightSpecKind::csv_file || kind == app::LightSpecKind::ink_file;
    recipe.lights = file ? std::filesystem::absolute(f.lights).string() : f.lights;
  }
  if (!f.title.empty()) recipe.title = f.title;
  if (!f.attribution.empty()) recipe.attribution = f.attribution;
  if (f.decimate_ratio) recipe.decimate = mesh::DecimateTarget{std::nullopt, *f.decimate_ratio};
  // The recipe's own checks, again after the flags changed it (they add the warnings anew).
  recipe.warnings.clear();
  AE_TRY(recipe::validate_recipe(recipe), f.recipe.empty() ? std::string("invalid layers") : "invalid recipe " + f.recipe);
  return recipe;
}

int run_print2d_command(const Print2dFlags& flags, app::Progress& progress, std::ostream& out, std::ostream& err) {
  if (flags.recipe.empty() && flags.layers.empty()) {
    err << "edutainer print2d: give a recipe file or at least one --layer NAME:INK:FILE\n";
    return kExitUsage;
  }
  auto recipe = recipe_from_flags(flags);
  if (!recipe) {
    err << "edutainer print2d: " << recipe.error().message() << "\n";
    return kExitUsage;  // every error here is in the flags or the recipe file
  }
  auto result = app::run_print2d(*recipe, flags.out, progress);
  if (!result) {
    err << "edutainer print2d: " << result.error().message() << "\n";
    return exit_code_for(result.error());
  }
  // -q: nothing on stdout; a failed reveal check is still said, with its table, on stderr.
  if (!flags.quiet) {
    const std::filesystem::path dir = std::filesystem::absolute(result->out_dir);
    out << fmt::format("wrote {} files in {:.2f} s to {}\n", result->files.size(), result->seconds, dir.string());
    for (const std::string& file : result->files) out << "  " << (dir / file).string() << "\n";
    print_verdict(out, result->verdict, result->judged_under);
  }
  if (!result->verdict.pass) {
    if (flags.quiet) print_verdict(err, result->verdict, result->judged_under);  // why, even when quiet
    err << "warning: the print does not pass its reveal check (see above and report.json)\n";
    if (flags.strict) return kExitCheckFailed;
  }
  return kExitOk;
}

int run_verify_command(const VerifyFlags& flags, std::ostream& out, std::ostream& err) {
  app::VerifyOverrides overrides;
  if (!flags.model.empty()) {
    const auto model = optics::parse_ink_model(flags.model);
    if (!model) {
      err << "edutainer verify: " << bad_choice("--model", flags.model, model_choices()).message() << "\n";
      return kExitUsage;
    }
    overrides.model = *model;
  }
  if (!flags.lights.empty()) overrides.lights = flags.lights;
  overrides.min_iou = flags.min_iou;
  overrides.max_leak = flags.max_leak;
  if (!flags.light_log.empty()) return run_light_log_verify(flags, overrides, out, err);
  if (!flags.lamp.empty() || !flags.schedule_check.empty() || flags.step_tolerance || flags.min_step_ms) {
    err << "edutainer verify: --lamp, --schedule-check, --step-tolerance and --min-step-ms need --light-log\n";
    return kExitUsage;
  }
  auto outcome = app::verify_print_dir(flags.dir, overrides);
  if (!outcome) {
    err << "edutainer verify: " << outcome.error().message() << "\n";
    return exit_code_for(outcome.error());
  }
  const bool papercraft = !outcome->net_summary.empty() && app::is_papercraft_dir(flags.dir);
  if (papercraft) {  // the net, then the lit renders against the projected masks, both from the files
    papercraft::RevealThresholds thresholds;
    thresholds.min_iou = flags.min_iou.value_or(thresholds.min_iou);
    thresholds.max_leak = flags.max_leak.value_or(thresholds.max_leak);
    auto lit = app::verify_papercraft_dir(flags.dir, thresholds);
    if (!lit) {
      err << "edutainer verify: " << lit.error().message() << "\n";
      return exit_code_for(lit.error());
    }
    for (std::string& failure : lit->failures) outcome->verdict.failures.push_back(std::move(failure));
    outcome->verdict.pass = outcome->verdict.pass && lit->pass;
  }
  if (!outcome->net_summary.empty()) {
    out << outcome->net_summary;
    for (const std::string& failure : outcome->verdict.failures) out << "  failed: " << failure << "\n";
  } else {
    print_verdict(out, outcome->verdict, outcome->judged_under);
  }
  if (!outcome->verdict.pass) {
    err << fmt::format("edutainer verify: {} does not pass: {} problem(s)\n", flags.dir, outcome->verdict.failures.size());
    return kExitCheckFailed;
  }
  if (!outcome->net_summary.empty()) {
    out << flags.dir
        << " passes: the net's faces are its paper faces, nothing overlaps or leaves the margins, every "
           "cut edge has one tab and matching labels, gluing gives the paper mesh back, and report.json "
           "and net.pdf agree"
        << (papercraft ? "; every structure is revealed by its light in the lit renders, outside and inside" : "")
        << "\n";
    return kExitOk;
  }
  out << flags.dir << " passes: every layer is revealed by its light, no other layer leaks beyond the budget, and "
                      "every output matches the page\n";
  return kExitOk;
}

}  // namespace ae::cli
