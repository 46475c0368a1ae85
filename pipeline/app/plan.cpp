// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/app/plan.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>
#include <opencv2/imgproc.hpp>
#include <set>

#include "common/parallel/parallel_for.h"
#include "optics/ink_model.h"
#include "optics/verify.h"
#include "pipeline/app/print2d.h"
#include "pipeline/render/brighten.h"
#include "pipeline/render/composite.h"
#include "pipeline/render/render_layers.h"

namespace ae::app {
namespace {

constexpr std::array<optics::Ink, 3> kProcessInks{optics::Ink::cyan, optics::Ink::magenta, optics::Ink::yellow};

// A contrast of a structure that is black under its light is not infinite on paper: flare (§1)
// caps it near 50; the cap only keeps the figures finite.
constexpr double kMaxContrast = 1000;

cv::Mat dilated(const cv::Mat& mask, int radius) {
  if (radius <= 0) return mask.clone();
  cv::Mat out;
  cv::dilate(mask, out, cv::getStructuringElement(cv::MORPH_RECT, {2 * radius + 1, 2 * radius + 1}));
  return out;
}

cv::Mat binary(const cv::Mat& mask) {
  cv::Mat out;
  cv::compare(mask, 0, out, cv::CMP_GT);
  return out;
}

// Median of `image` (CV_32FC1) where `where` is non-zero; nullopt for an empty region.
std::optional<double> median_in(const cv::Mat& image, const cv::Mat& where) {
  std::vector<float> values;
  for (int r = 0; r < image.rows; ++r) {
    const float* v = image.ptr<float>(r);
    const std::uint8_t* w = where.ptr<std::uint8_t>(r);
    for (int c = 0; c < image.cols; ++c)
      if (w[c] != 0) values.push_back(v[c]);
  }
  if (values.empty()) return std::nullopt;
  auto mid = values.begin() + std::ptrdiff_t(values.size() / 2);
  std::nth_element(values.begin(), mid, values.end());
  return double(*mid);
}

bool shares_process_ink(optics::Ink a, optics::Ink b) {
  const auto ca = optics::process_components(a), cb = optics::process_components(b);
  return (ca[0] * cb[0] + ca[1] * cb[1] + ca[2] * cb[2]) > 0;
}

Status check_scene(const PlanScene& scene) {
  if (scene.structures.empty()) return fail(ErrorKind::invalid_input, "failed to plan: the scene has no structures");
  const cv::Size size = scene.structures.front().mask.size();
  for (const PlanStructure& s : scene.structures) {
    const auto bad = [&](const std::string& why) {
      return fail(ErrorKind::invalid_input, fmt::format("failed to plan: structure \"{}\" {}", s.name, why));
    };
    if (s.name.empty()) return fail(ErrorKind::invalid_input, "failed to plan: a structure has no name");
    if (s.mask.empty() || s.mask.type() != CV_8UC1) return bad("has no CV_8UC1 mask");
    if (s.coverage.type() != CV_32FC1) return bad("has no CV_32FC1 coverage");
    if (s.mask.size() != size || s.coverage.size() != size) return bad("differs in size from the first structure");
    if (cv::checkRange(s.coverage, true, nullptr, 0.0, 1.0 + 1e-6) == false)
      return bad("has coverage outside [0, 1] or NaN");
  }
  return ok();
}

// Largest set of structures that all overlap each other (brute force: n ≤ kMaxPlanStructures).
std::vector<std::size_t> largest_clique(const std::vector<std::vector<bool>>& overlaps) {
  const std::size_t n = overlaps.size();
  std::vector<std::size_t> best;
  for (std::uint32_t subset = 1; subset < (1u << n); ++subset) {
    std::vector<std::size_t> members;
    for (std::size_t i = 0; i < n; ++i)
      if (subset & (1u << i)) members.push_back(i);
    if (members.size() <= best.size()) continue;
    bool clique = true;
    for (std::size_t a = 0; a < members.size() && clique; ++a)
      for (std::size_t b = a + 1; b < members.size() && clique; ++b) clique = overlaps[members[a]][members[b]];
    if (clique) best = members;
  }
  return best;
}

std::string names_of(const PlanScene& scene, const std::vector<std::size_t>& members) {
  std::string out;
  for (std::size_t k = 0; k < members.size(); ++k) {
    if (k > 0) out += k + 1 == members.size() ? " and " : ", ";
    out += scene.structures[members[k]].name;
  }
  return out;
}

// Backtracking search of candidate_assignments: structure i gets an ink compatible with 0..i-1.
struct Search {
  const PlanScene& scene;
  const std::vector<std::vector<bool>>& overlaps;
  std::size_t limit;
  std::size_t needed_inks;
  Candidates out;
  std::vector<optics::Ink> current;

  void run(std::size_t i) {
    const std::size_t n = scene.structures.size();
    if (i == n) {
      std::set<optics::Ink> distinct(current.begin(), current.end());
      if (distinct.size() < needed_inks) return;
      ++out.found;
      if (out.assignments.size() < limit) out.assignments.push_back({current});
      return;
    }
    const PlanStructure& s = scene.structures[i];
    std::vector<optics::Ink> choices;
    if (s.fixed_ink)
      choices.push_back(*s.fixed_ink);
    else
      choices.assign(kProcessInks.begin(), kProcessInks.end());
    for (const optics::Ink ink : choices) {
      bool fits = true;
      for (std::size_t j = 0; j < i && fits; ++j) {
        if (s.fixed_ink && scene.structures[j].fixed_ink) continue;  // the recipe's own choice
        if (!shares_process_ink(ink, current[j])) continue;
        // With no more structures than inks, each gets its own; with more, sharing needs disjoint masks.
        fits = n > kProcessInks.size() && !overlaps[i][j];
      }
      if (!fits) continue;
      current.push_back(ink);
      run(i + 1);
      current.pop_back();
    }
  }
};

std::string format_number(double v) { return std::isfinite(v) ? fmt::format("{:.2f}", v) : std::string("not finite"); }

// The verdict class ranks before the score: a row that meets the target beats any that does not.
int verdict_rank(const PlanFigures& f) { return f.meets_target ? 2 : (f.usable ? 1 : 0); }

}  // namespace

std::string_view name(Separation separation) {
  return separation == Separation::compensated ? "compensated" : "direct";
}

std::vector<InkGroup> ink_groups(const PlanScene& scene, const Assignment& assignment) {
  std::vector<InkGroup> groups;
  for (std::size_t i = 0; i < scene.structures.size() && i < assignment.ink_of.size(); ++i) {
    const PlanStructure& s = scene.structures[i];
    const optics::Ink ink = assignment.ink_of[i];
    auto it = std::find_if(groups.begin(), groups.end(), [&](const InkGroup& g) { return g.ink == ink; });
    if (it == groups.end()) {
      groups.push_back({s.name, ink, {i}, s.coverage.clone(), binary(s.mask)});
      continue;
    }
    it->label += "+" + s.name;
    it->members.push_back(i);
    cv::max(it->coverage, s.coverage, it->coverage);  // members never overlap, so max = their sum
    cv::bitwise_or(it->mask, binary(s.mask), it->mask);
  }
  return groups;
}

std::string assignment_text(const PlanScene& scene, const Assignment& assignment) {
  std::string out;
  for (const InkGroup& g : ink_groups(scene, assignment))
    out += (out.empty() ? "" : " ") + g.label + "=" + std::string(optics::name(g.ink));
  return out;
}

Result<cv::Mat> direct_separation(const std::vector<InkGroup>& groups, const optics::LightSet& /*lights*/) {
  std::vector<render::InkedCoverage> inked;
  for (const InkGroup& g : groups) inked.push_back({&g.coverage, g.ink});
  return render::composite_cmy(inked);
}

Separator compensated_separator(const optics::ModelOptions& model, const optics::SeparationOptions& options) {
  return [model, options](const std::vector<InkGroup>& groups, const optics::LightSet& lights) -> Result<cv::Mat> {
    auto cmy = direct_separation(groups, lights);
    if (!cmy) return cmy;
    auto use = optics::coverage_use(*cmy, options.grid);
    if (!use) return use.error();
    auto table = optics::build_separation(lights, optics::InkModelKind::measured, model, options, &*use);
    if (!table) return table.error().context("failed to compensate the separation");
    if (auto applied = optics::apply_separation(*table, *cmy); !applied) return applied.error();
    return cmy;
  };
}

Result<PlanFigures> evaluate(const PlanScene& scene, const Assignment& assignment, const optics::LightSet& lights,
                             Separation separation, const Separator& separate, const PlanTargets& targets,
                             const optics::ModelOptions& model) {
  AE_TRY(check_scene(scene), "failed to evaluate an assignment");
  if (assignment.ink_of.size() != scene.structures.size())
    return fail(ErrorKind::invalid_input, fmt::format("failed to evaluate an assignment: {} inks for {} structures",
                                                      assignment.ink_of.size(), scene.structures.size()));
  if (!separate) return fail(ErrorKind::invalid_input, "failed to evaluate an assignment: no separation given");
  const std::vector<InkGroup> groups = ink_groups(scene, assignment);
  PlanFigures f;
  f.assignment = assignment;
  f.assignment_label = assignment_text(scene, assignment);
  f.lights = lights.name;
  f.lights_label = lights.label;
  f.separation = separation;
  const std::string what =
      fmt::format("failed to evaluate {} under {} ({})", f.assignment_label, lights.name, name(separation));

  auto cmy = separate(groups, lights);
  if (!cmy) return cmy.error().context(what);
  std::vector<optics::LayerSpec> specs;
  for (const InkGroup& g : groups) specs.push_back({g.label, g.ink, g.mask});
  optics::VerifyOptions verify_options;
  verify_options.keep_revealed = false;
  verify_options.model = model;
  verify_options.ssim_max_side = 128;  // SSIM is not used here
  auto verdict = optics::verify_print(*cmy, specs, lights.by_primary, optics::InkModelKind::measured,
                                      {targets.min_iou, targets.max_leak}, verify_options);
  if (!verdict) return verdict.error().context(what);

  // Background of a group: the figure area (every mask, widened by 6 px) outside the group's own
  // ±2 px mask. It holds the other structures as they show under this light, so a ghost darkens it.
  cv::Mat all = cv::Mat::zeros(cmy->size(), CV_8UC1);
  for (const InkGroup& g : groups) cv::bitwise_or(all, g.mask, all);
  const cv::Mat figure_area = dilated(all, 6);

  f.worst_contrast = std::numeric_limits<double>::infinity();
  f.worst_iou = 1;
  f.score = std::numeric_limits<double>::infinity();
  double darkest_background = 1;
  std::vector<std::string> failures;
  for (const InkGroup& g : groups) {
    cv::Mat background = figure_area & ~dilated(g.mask, 2);
    for (const std::string& primary : optics::revealing_primaries(g.ink)) {
      const auto light = lights.by_primary.find(primary);
      if (light == lights.by_primary.end())
        return fail(ErrorKind::invalid_input, fmt::format("{}: the light set has no {} light", what, primary));
      auto seen = optics::reveal(*cmy, light->second, optics::InkModelKind::measured, model);
      if (!seen) return seen.error().context(what);
      const double structure = median_in(*seen, g.mask).value_or(1.0);  // an empty mask: verify fails it
      const double bg = median_in(*seen, background).value_or(1.0);     // nothing around it: paper
      const double contrast = std::min(kMaxContrast, structure > 0 ? bg / structure : kMaxContrast);
      darkest_background = std::min(darkest_background, bg);
      double leak = 0;  // the worst ghost this light shows beside the group
      for (const optics::LayerFigures& row : verdict->layers) {
        if (row.layer != g.label || row.light != light->second.name) continue;
        for (const auto& [other, value] : row.leak_by_layer) leak = std::max(leak, value);
      }
      if (!(contrast >= f.worst_contrast)) {
        f.worst_contrast = contrast;
        f.worst_contrast_group = fmt::format("{} under {}", g.label, light->second.name);
      }
      f.score = std::min(f.score, (1.0 - 1.0 / contrast) - leak);
    }
  }
  for (const optics::LayerFigures& row : verdict->layers) {
    if (!(row.iou >= f.worst_iou)) {
      f.worst_iou = row.iou;
      f.worst_iou_where = fmt::format("{} under {}", row.layer, row.light);
    }
    for (const auto& [other, value] : row.leak_by_layer) {
      if (!(value <= f.worst_leak)) {
        f.worst_leak = value;
        f.worst_leak_where = fmt::format("{} under {}", other, row.light);
      }
    }
  }
  f.darkest_background = darkest_background;

  const bool finite = std::isfinite(f.worst_contrast) && std::isfinite(f.worst_leak) && std::isfinite(f.worst_iou) &&
                      std::isfinite(f.score);
  // verify_print's own failures that no bar here covers: an empty mask, a page without ink.
  for (const std::string& failure : verdict->failures)
    if (failure.find("covers nothing") != std::string::npos || failure.find("no ink") != std::string::npos ||
        failure.find("not a finite") != std::string::npos)
      failures.push_back(failure);
  if (!finite) failures.push_back("a figure is not a finite number");
  const auto check = [&](double iou, double leak, double contrast, std::vector<std::string>* why) {
    bool good = failures.empty();
    if (!(f.worst_iou >= iou)) {
      good = false;
      if (why) why->push_back(fmt::format("{} IoU {} < {:.2f}", f.worst_iou_where, format_number(f.worst_iou), iou));
    }
    if (!(f.worst_leak <= leak)) {
      good = false;
      if (why)
        why->push_back(fmt::format("{} leaks {} > {:.2f}", f.worst_leak_where, format_number(f.worst_leak), leak));
    }
    if (!(f.worst_contrast >= contrast)) {
      good = false;
      if (why)
        why->push_back(fmt::format("{} contrast {}:1 < {:.1f}:1", f.worst_contrast_group,
                                   format_number(f.worst_contrast), contrast));
    }
    return good;
  };
  f.meets_target = check(targets.min_iou, targets.max_leak, targets.min_contrast, nullptr) &&
                   f.darkest_background >= targets.min_background;
  std::vector<std::string> why = failures;
  f.usable = check(targets.usable_iou, targets.usable_leak, targets.usable_contrast, &why);
  if (f.meets_target)
    f.verdict = "meets the target";
  else if (f.usable)
    f.verdict = "usable";
  else
    f.verdict = "fails: " + fmt::format("{}", fmt::join(why, "; "));
  if (!finite) f.score = -std::numeric_limits<double>::infinity();
  return f;
}

std::vector<std::vector<bool>> overlap_graph(const PlanScene& scene, int tolerance_px) {
  const std::size_t n = scene.structures.size();
  std::vector<cv::Mat> wide;
  for (const PlanStructure& s : scene.structures) wide.push_back(dilated(binary(s.mask), tolerance_px));
  std::vector<std::vector<bool>> graph(n, std::vector<bool>(n, false));
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      // ±tolerance on each mask: touching within 2 × tolerance counts as overlapping.
      const bool touch = cv::countNonZero(wide[i] & wide[j]) > 0;
      graph[i][j] = graph[j][i] = touch;
    }
  return graph;
}

Result<Candidates> candidate_assignments(const PlanScene& scene, std::size_t limit) {
  AE_TRY(check_scene(scene), "failed to find ink assignments");
  const std::size_t n = scene.structures.size();
  if (n > kMaxPlanStructures)
    return fail(ErrorKind::invalid_input,
                fmt::format("failed to find ink assignments: {} structures, at most {} can be "
                            "planned (group them in the recipe)",
                            n, kMaxPlanStructures));
  const auto overlaps = overlap_graph(scene);
  Search search{scene, overlaps, std::max<std::size_t>(limit, 1), std::min(n, kProcessInks.size()), {}, {}};
  search.run(0);
  if (search.out.found > 0) return std::move(search.out);

  const std::vector<std::size_t> clique = largest_clique(overlaps);
  if (clique.size() > kProcessInks.size())
    return fail(
        ErrorKind::invalid_input,
        fmt::format("failed to find ink assignments: {} all overlap each other in the view, and structures that "
                    "share an ink must not overlap (three inks for {} structures)",
                    names_of(scene, clique), clique.size()));
  std::vector<std::string> pairs;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j)
      if (overlaps[i][j]) pairs.push_back(scene.structures[i].name + "/" + scene.structures[j].name);
  return fail(ErrorKind::invalid_input,
              fmt::format("failed to find ink assignments: no grouping of the {} structures into three inks keeps "
                          "overlapping ones apart (overlapping: {}){}",
                          n, fmt::join(pairs, ", "),
                          std::any_of(scene.structures.begin(), scene.structures.end(),
                                      [](const PlanStructure& s) { return s.fixed_ink.has_value(); })
                              ? "; the recipe's fixed inks narrow it further"
                              : ""));
}

Result<Plan> make_plan(const PlanScene& scene, const PlanOptions& options) {
  if (options.light_sets.empty()) return fail(ErrorKind::invalid_input, "failed to plan: no light set given");
  if (options.separations.empty()) return fail(ErrorKind::invalid_input, "failed to plan: no separation given");
  auto candidates = candidate_assignments(scene);
  if (!candidates) return candidates.error();
  Plan plan;
  if (candidates->found > candidates->assignments.size())
    plan.notes.push_back(fmt::format("{} assignments exist; the first {} were ranked", candidates->found,
                                     candidates->assignments.size()));
  struct Job {
    std::size_t assignment, light_set;
    Separation separation;
  };
  std::vector<Job> jobs;
  for (const Separation separation : options.separations) {
    if (separation == Separation::compensated && !options.compensated) {
      plan.notes.push_back("compensated separation is not available in this build: only direct rows are ranked");
      continue;
    }
    for (std::size_t l = 0; l < options.light_sets.size(); ++l)
      for (std::size_t a = 0; a < candidates->assignments.size(); ++a) jobs.push_back({a, l, separation});
  }
  if (jobs.empty()) return fail(ErrorKind::invalid_input, "failed to plan: no separation that this build can make");
  std::vector<PlanFigures> rows(jobs.size());
  const Separator direct = direct_separation;
  AE_TRY(parallel::parallel_for_status(
             jobs.size(),
             [&](std::size_t k) -> Status {
               const Job& job = jobs[k];
               auto figures =
                   evaluate(scene, candidates->assignments[job.assignment], options.light_sets[job.light_set],
                            job.separation, job.separation == Separation::compensated ? options.compensated : direct,
                            options.targets, options.model);
               if (!figures) return figures.error();
               rows[k] = std::move(figures).value();
               return ok();
             },
             std::max(1u, options.workers)),
         "failed to plan");
  std::vector<std::size_t> order(rows.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const PlanFigures &x = rows[a], &y = rows[b];
    if (verdict_rank(x) != verdict_rank(y)) return verdict_rank(x) > verdict_rank(y);
    if (x.score != y.score) return x.score > y.score;
    return x.worst_contrast > y.worst_contrast;
  });
  for (const std::size_t k : order) plan.rows.push_back(std::move(rows[k]));
  for (const optics::LightSet& set : options.light_sets) {
    const auto it =
        std::find_if(plan.rows.begin(), plan.rows.end(), [&](const PlanFigures& r) { return r.lights == set.name; });
    if (it != plan.rows.end()) plan.best_per_light_set.push_back(std::size_t(it - plan.rows.begin()));
  }
  return plan;
}

nlohmann::json to_json(const PlanFigures& row) {
  const auto number = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
  return {{"assignment", row.assignment_label},
          {"lights", row.lights},
          {"lights_label", row.lights_label},
          {"separation", name(row.separation)},
          {"worst_contrast", number(row.worst_contrast)},
          {"worst_contrast_at", row.worst_contrast_group},
          {"worst_leak", number(row.worst_leak)},
          {"worst_leak_at", row.worst_leak_where},
          {"worst_iou", number(row.worst_iou)},
          {"worst_iou_at", row.worst_iou_where},
          {"darkest_background", number(row.darkest_background)},
          {"score", number(row.score)},
          {"verdict", row.verdict}};
}

nlohmann::json to_json(const Plan& plan) {
  nlohmann::json rows = nlohmann::json::array();
  for (const PlanFigures& row : plan.rows) rows.push_back(to_json(row));
  nlohmann::json lamps = nlohmann::json::array();
  for (const std::size_t k : plan.best_per_light_set) lamps.push_back(to_json(plan.rows[k]));
  return {{"rows", rows}, {"best_per_light_set", lamps}, {"notes", plan.notes}};
}

nlohmann::json to_json(const InkChoice& choice) {
  nlohmann::json out = to_json(choice.best);
  out["candidates"] = choice.candidates;
  out["why"] = choice.why;
  return out;
}

Result<InkChoice> best_choice(const Plan& plan) {
  if (plan.rows.empty()) return fail(ErrorKind::invalid_input, "failed to choose the inks: nothing was ranked");
  InkChoice choice;
  choice.best = plan.rows.front();
  choice.candidates = plan.rows.size();
  choice.why =
      fmt::format("best of {} rows under {} ({}): score {:.2f}, worst contrast {:.2f}:1, worst leak {:.3f}, {}",
                  plan.rows.size(), choice.best.lights, name(choice.best.separation), choice.best.score,
                  choice.best.worst_contrast, choice.best.worst_leak, choice.best.verdict);
  return choice;
}

cv::Size plan_size_for(cv::Size image_area_px, int page_dpi) {
  const double scale = page_dpi > kPlanDpi ? double(kPlanDpi) / double(page_dpi) : 1.0;
  return {std::max(16, int(std::lround(image_area_px.width * scale))),
          std::max(16, int(std::lround(image_area_px.height * scale)))};
}

Result<PlanScene> render_plan_scene(const recipe::Recipe& recipe, const std::vector<LoadedLayer>& layers,
                                    const camera::Camera& camera, cv::Size plan_size) {
  std::vector<std::vector<const mesh::TriMesh*>> geometry;
  for (const LoadedLayer& layer : layers) {
    geometry.emplace_back();
    for (const mesh::TriMesh& m : layer.meshes) geometry.back().push_back(&m);
  }
  render::RenderOptions options = recipe.render;
  options.width = plan_size.width;
  options.height = plan_size.height;
  auto rendered = render::render_layers(geometry, camera, options);
  if (!rendered) return rendered.error().context("failed to render the scene for the ink chooser");
  PlanScene scene;
  for (std::size_t i = 0; i < rendered->size() && i < recipe.layers.size(); ++i) {
    render::LayerImage& image = (*rendered)[i];
    const recipe::LayerRecipe& layer = recipe.layers[i];
    AE_TRY(render::brighten_in_place(image, recipe.brighten), fmt::format("failed to ink layer \"{}\"", layer.name));
    PlanStructure s{layer.name, image.density, image.mask, std::nullopt};
    if (!layer.ink_auto) s.fixed_ink = layer.ink;
    scene.structures.push_back(std::move(s));
  }
  return scene;
}

Result<PlanScene> plan_scene_from_recipe(const recipe::Recipe& recipe, Progress& progress) {
  auto plan = check_print_plan(recipe);
  if (!plan) return plan.error();
  const print::PageLayout* layout = &plan->layout;
  auto layers = load_layers(recipe, progress);
  if (!layers) return layers.error();
  mesh::Box3 box;
  for (const LoadedLayer& layer : *layers)
    for (const mesh::TriMesh& m : layer.meshes) box.add(mesh::bounds(m));
  const cv::Rect area = layout->image_area_px;
  auto camera = camera::fit_camera(recipe.view, box, double(area.width) / double(area.height));
  if (!camera) return camera.error().context("failed to place the camera");
  const cv::Size size = plan_size_for(area.size(), recipe.page.dpi);
  progress.begin(
      fmt::format("rendering {} layers at {} x {} for the ink chooser", layers->size(), size.width, size.height));
  auto scene = render_plan_scene(recipe, *layers, *camera, size);
  progress.end();
  return scene;
}

Result<InkChoice> choose_inks(const recipe::Recipe& recipe, const std::vector<LoadedLayer>& layers,
                              const camera::Camera& camera, cv::Size image_area, const optics::LightSet& lights,
                              Progress& progress) {
  const cv::Size size = plan_size_for(image_area, recipe.page.dpi);
  progress.begin(fmt::format("choosing the inks (layers rendered at {} x {})", size.width, size.height));
  auto scene = render_plan_scene(recipe, layers, camera, size);
  if (!scene) return scene.error();
  PlanOptions options;
  options.light_sets = {lights};
  // What print2d will print: the recipe's separation, for these lights' printed-sheet model.
  options.model = optics::sheet_model(lights);
  if (recipe.separation.mode == recipe::SeparationMode::compensated) {
    options.separations = {Separation::compensated};
    options.compensated = compensated_separator(options.model, recipe::separation_options(recipe.separation));
  } else {
    options.separations = {Separation::direct};
  }
  auto plan = make_plan(*scene, options);
  if (!plan) return plan.error().context("failed to choose the inks for ink = \"auto\"");
  auto choice = best_choice(*plan);
  if (!choice) return choice.error();
  for (const InkGroup& g : ink_groups(*scene, choice->best.assignment))
    if (g.members.size() > 1)
      progress.warn(fmt::format("{} share the ink {}: they never overlap in the view and are revealed together",
                                names_of(*scene, g.members), optics::name(g.ink)));
  progress.end();
  return choice;
}

}  // namespace ae::app
