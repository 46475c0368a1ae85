// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/cli/plan_command.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <ostream>
#include <set>

#include "common/exit_codes.h"
#include "pipeline/recipe/recipe.h"

namespace ae::cli {
namespace {

std::string figure(double v, const char* format) {
  return std::isfinite(v) ? fmt::format(fmt::runtime(format), v) : std::string("—");
}

// The recipe's own assignment as the chooser labels it, to mark its row ("" with auto inks).
std::string recipe_assignment_text(const recipe::Recipe& recipe, const app::PlanScene& scene) {
  app::Assignment own;
  for (const recipe::LayerRecipe& layer : recipe.layers) {
    if (layer.ink_auto) return "";
    own.ink_of.push_back(layer.ink);
  }
  return app::assignment_text(scene, own);
}

}  // namespace

std::vector<optics::LightSet> plan_default_light_sets(const app::LightSources& sources, std::string& note) {
  std::vector<optics::LightSet> sets;
  for (const char* name : {"led", "gel"}) sets.push_back(optics::builtin_light_set(name).value());
  auto families = app::catalogue_light_sets(sources);
  if (!families) {
    note = "the catalogue's lamps are left out: " + families.error().message();
    return sets;
  }
  for (optics::LightSet& set : *families) sets.push_back(std::move(set));
  return sets;
}

Result<optics::LightSet> resolve_plan_light_set(const std::string& spec, const app::LightSources& sources) {
  if (spec.empty()) {
    auto known = app::known_light_set_names(sources);
    return fail(ErrorKind::invalid_input,
                fmt::format("--lights: an empty light set name (known: {})",
                            known ? fmt::format("{}", fmt::join(*known, ", ")) : std::string("led, gel, ideal")));
  }
  auto set = app::resolve_light_set(spec, sources);
  if (!set) return set.error().context("--lights");
  return set;
}

void print_plan(std::ostream& out, const app::Plan& plan, const std::string& recipe_assignment) {
  std::size_t width = std::string_view("assignment").size();
  std::size_t lights_width = std::string_view("lights").size();
  for (const app::PlanFigures& row : plan.rows) {
    width = std::max(width, row.assignment_label.size() + 2);
    lights_width = std::max(lights_width, row.lights.size());
  }
  out << fmt::format("{:<{}}  {:<{}} {:<12} {:>9} {:>6} {:>5} {:>6}  {}\n", "assignment", width, "lights", lights_width,
                     "separation", "contrast", "leak", "IoU", "score", "verdict");
  for (const app::PlanFigures& row : plan.rows) {
    const std::string label = row.assignment_label + (row.assignment_label == recipe_assignment ? " *" : "");
    out << fmt::format("{:<{}}  {:<{}} {:<12} {:>9} {:>6} {:>5} {:>6}  {}\n", label, width, row.lights, lights_width,
                       app::name(row.separation), figure(row.worst_contrast, "{:.2f}:1"),
                       figure(row.worst_leak, "{:.3f}"), figure(row.worst_iou, "{:.2f}"), figure(row.score, "{:.2f}"),
                       row.verdict);
  }
  if (!recipe_assignment.empty()) out << "* the recipe's own assignment\n";
  out << "\nwhich lamp should I buy (the best assignment under each light set):\n";
  std::size_t name_width = 0, label_width = 0;
  for (const std::size_t k : plan.best_per_light_set) {
    name_width = std::max(name_width, plan.rows[k].lights.size());
    label_width = std::max(label_width, plan.rows[k].lights_label.size());
  }
  for (const std::size_t k : plan.best_per_light_set) {
    const app::PlanFigures& row = plan.rows[k];
    out << fmt::format("  {:<{}} {:<{}} score {:>5}  contrast {:>8}  leak {:>6}  {}  with {} ({})\n", row.lights,
                       name_width, row.lights_label, label_width, figure(row.score, "{:.2f}"),
                       figure(row.worst_contrast, "{:.2f}:1"), figure(row.worst_leak, "{:.3f}"), row.verdict,
                       row.assignment_label, app::name(row.separation));
  }
  for (const std::string& note : plan.notes) out << "note: " << note << "\n";
}

int run_plan_command(const PlanFlags& flags, app::Progress& progress, std::ostream& out, std::ostream& err) {
  const auto usage = [&err](const std::string& message) {
    err << "edutainer plan: " << message << "\n";
    return kExitUsage;
  };
  if (flags.recipe.empty()) return usage("give a recipe file");
  auto recipe = recipe::read_recipe(flags.recipe);
  if (!recipe) return usage(recipe.error().message());
  // Light sets before the rendering: a typo fails in milliseconds. FILE specs are relative to the
  // working folder, as for print2d's --lights.
  const app::LightSources sources{std::filesystem::current_path(), std::nullopt, std::nullopt};
  app::PlanOptions options;
  std::string families_note;
  if (flags.lights.empty()) {
    options.light_sets = plan_default_light_sets(sources, families_note);
  } else {
    std::set<std::string> seen;
    for (const std::string& spec : flags.lights) {
      if (!seen.insert(spec).second) continue;  // "--lights led,led" ranks the LEDs once
      auto set = resolve_plan_light_set(spec, sources);
      if (!set) {
        err << "edutainer plan: " << set.error().message() << "\n";
        return exit_code_for(set.error());
      }
      options.light_sets.push_back(std::move(set).value());
    }
  }

  auto scene = app::plan_scene_from_recipe(*recipe, progress);
  if (!scene) {
    err << "edutainer plan: " << scene.error().message() << "\n";
    return exit_code_for(scene.error());
  }
  for (app::PlanStructure& s : scene->structures) s.fixed_ink.reset();  // plan ranks every assignment
  const std::string own = recipe_assignment_text(*recipe, *scene);
  progress.begin("ranking ink assignments");
  auto plan = app::make_plan(*scene, options);
  progress.end();
  if (!plan) {
    err << "edutainer plan: " << plan.error().message() << "\n";
    return exit_code_for(plan.error());
  }
  if (!families_note.empty()) plan->notes.push_back(families_note);
  if (flags.json) {
    nlohmann::json j = app::to_json(*plan);
    j["recipe"] = flags.recipe;
    j["recipe_assignment"] = own;
    out << j.dump(2) << "\n";
  } else {
    print_plan(out, *plan, own);
  }
  return kExitOk;
}

}  // namespace ae::cli
