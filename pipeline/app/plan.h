// SPDX-License-Identifier: GPL-2.0-or-later
// The light-and-ink chooser behind `edutainer plan` and `ink = "auto"` (docs/plan.md): which
// structure goes on which ink, under which light set, with which separation, reveals best?
//
// The scene is rendered once at a low resolution (plan_dpi) and each structure's brightened
// coverage and mask are kept. Every assignment of structures to inks (3! = 6 for three; groups of
// never-overlapping structures for more) is then composited (and compensated) under every light
// set and judged under the measured model: each group's contrast (background ÷ structure luminance
// under its light) and optics::verify_print's figures (IoU, leak), all under the model of the
// printed sheet (optics::printed_sheet_model: FOGRA39 dot gain). The rows are ranked by the
// reveal score: min over groups of (1 − 1/contrast) − worst leak under that group's light.
// Everything here but render_plan_scene is pure.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include "firmware_iface/core/result.h"
#include "optics/ink.h"
#include "optics/light_set.h"
#include "optics/separation.h"
#include "pipeline/app/layer_loader.h"
#include "pipeline/app/progress.h"
#include "pipeline/camera/camera.h"
#include "pipeline/recipe/recipe.h"

namespace ae::app {

/// The chooser renders the page at this resolution (the page's own when lower): enough for masks
/// and medians, a small fraction of a print's time (A4: ~ 370 × 500 px image area).
inline constexpr int kPlanDpi = 50;

/// One structure as the chooser sees it, all of one size.
struct PlanStructure {
  std::string name;
  cv::Mat coverage;  ///< CV_32FC1 in [0, 1]: the brightened ink coverage (render/brighten.h)
  cv::Mat mask;      ///< CV_8UC1, non-zero = inside (the silhouette)
  /// The ink the recipe fixes for it; empty = free (ink = "auto", or every structure for `plan`).
  std::optional<optics::Ink> fixed_ink;
};

struct PlanScene {
  std::vector<PlanStructure> structures;
};

enum class Separation { compensated, direct };
[[nodiscard]] std::string_view name(Separation separation);

/// One ink per structure, in the scene's order. Structures sharing an ink form a group, revealed
/// together and labelled "a+b".
struct Assignment {
  std::vector<optics::Ink> ink_of;
};

/// A group of structures printed in one ink (one structure, or several that never overlap).
struct InkGroup {
  std::string label;  ///< the members' names joined by "+"
  optics::Ink ink = optics::Ink::cyan;
  std::vector<std::size_t> members;
  cv::Mat coverage;  ///< CV_32FC1, the members' coverages together
  cv::Mat mask;      ///< CV_8UC1 0/255, the union of their masks
};

/// The groups of an assignment, in the order of their first member.
[[nodiscard]] std::vector<InkGroup> ink_groups(const PlanScene& scene, const Assignment& assignment);

/// "bones=cyan skin=yellow airways=magenta" (groups as "vessels+nerves=yellow").
[[nodiscard]] std::string assignment_text(const PlanScene& scene, const Assignment& assignment);

/// Makes a page's ink amounts (CV_32FC3 C, M, Y) from the groups, for one light set. Direct is the
/// plain subtractive composite; the compensated separation is plugged in where the build has one.
using Separator = std::function<Result<cv::Mat>(const std::vector<InkGroup>& groups, const optics::LightSet& lights)>;

/// render::composite_cmy of the groups (the light set is not needed).
[[nodiscard]] Result<cv::Mat> direct_separation(const std::vector<InkGroup>& groups, const optics::LightSet& lights);

/// The cross-talk-compensated separation (optics/separation.h) for the groups' direct composite:
/// the smallest pedestal reaching `options.min_contrast` on the coverages this page uses, under the
/// light set, for the model of the printed sheet `model`.
[[nodiscard]] Separator compensated_separator(const optics::ModelOptions& model,
                                              const optics::SeparationOptions& options = {});

/// The targets of issue 7 §2, which the verdict column reports against.
struct PlanTargets {
  double min_iou = 0.95, max_leak = 0.05, min_contrast = 2.0;  ///< "meets the target", with:
  double min_background = 0.5;  ///< every group's background at least this fraction of paper
  double usable_iou = 0.95, usable_leak = 0.10, usable_contrast = 1.5;  ///< "usable"
};

/// How one (assignment, light set, separation) reveals the scene.
struct PlanFigures {
  Assignment assignment;
  std::string assignment_label;  ///< assignment_text
  std::string lights;            ///< the light set's name
  std::string lights_label;
  Separation separation = Separation::direct;
  double worst_contrast = 0;  ///< min over groups of background ÷ structure luminance under its light
  std::string worst_contrast_group;
  double worst_leak = 0;         ///< max ghost (verify_print's leak_by_layer) under any light
  std::string worst_leak_where;  ///< "skin under blue-led"
  double worst_iou = 0;          ///< min IoU of verify_print's rows
  std::string worst_iou_where;
  double darkest_background = 1;  ///< min over groups of the background luminance (paper = 1)
  double score = 0;               ///< reveal score (docs/plan.md), higher is better, at most 1
  std::string verdict;            ///< "meets the target", "usable", or "fails: <why>"
  bool meets_target = false, usable = false;
};

/// The seam every row goes through: separate, then judge under the measured model.
/// @param[in] separate  how the page is made (direct_separation or a compensated one)
/// @return the figures, or an error for bad input (sizes, a light set without the lights the inks need)
[[nodiscard]] Result<PlanFigures> evaluate(const PlanScene& scene, const Assignment& assignment,
                                           const optics::LightSet& lights, Separation separation,
                                           const Separator& separate, const PlanTargets& targets = {},
                                           const optics::ModelOptions& model = optics::printed_sheet_model());

/// Which structures overlap in the view: masks that touch after a ±2 px dilation. [i][j].
[[nodiscard]] std::vector<std::vector<bool>> overlap_graph(const PlanScene& scene, int tolerance_px = 2);

/// At most this many structures: the search is exhaustive (3^n with pruning).
inline constexpr std::size_t kMaxPlanStructures = 12;

struct Candidates {
  std::vector<Assignment> assignments;
  std::size_t found = 0;  ///< how many exist (assignments holds the first `limit` of them)
};

/// Every assignment worth trying (docs/plan.md): structures whose inks share a process ink must
/// not overlap (overlap_graph), and min(3, n) distinct inks are used, so with up to three
/// structures each gets its own ink (3! = 6 for three) and more are grouped into three groups of
/// mutually non-overlapping structures. Fixed inks are kept (two fixed inks may clash: the recipe
/// asked for it). At most `limit` assignments, in the order found.
/// @return the candidates, or an invalid_input error saying why there is none: it names the
///         structures that all overlap each other
[[nodiscard]] Result<Candidates> candidate_assignments(const PlanScene& scene, std::size_t limit = 96);

struct PlanOptions {
  std::vector<optics::LightSet> light_sets;  ///< at least one
  std::vector<Separation> separations{Separation::compensated, Separation::direct};
  /// The model of the printed sheet: separations are made for it and judged under it.
  optics::ModelOptions model = optics::printed_sheet_model();
  /// Empty: compensated rows are skipped (noted).
  Separator compensated = compensated_separator(optics::printed_sheet_model());
  PlanTargets targets;
  unsigned workers = 2;
};

struct Plan {
  std::vector<PlanFigures> rows;   ///< best first (score, then worst contrast, then the order tried)
  std::vector<std::string> notes;  ///< e.g. "compensated separation is not available in this build"
  /// Per light set, its best row (index into rows), in the order of PlanOptions::light_sets:
  /// "which lamp should I buy".
  std::vector<std::size_t> best_per_light_set;
};

/// Rank every candidate assignment under every light set and separation.
/// @return the plan, or the first error (no candidate, bad scene, no light set)
[[nodiscard]] Result<Plan> make_plan(const PlanScene& scene, const PlanOptions& options);

/// The JSON of a plan (`plan --json`) and of one row (report.json's "ink_choice").
[[nodiscard]] nlohmann::json to_json(const PlanFigures& row);
[[nodiscard]] nlohmann::json to_json(const Plan& plan);

/// What `ink = "auto"` chose, for print2d and report.json's "ink_choice".
struct InkChoice {
  PlanFigures best;
  std::size_t candidates = 0;  ///< rows ranked
  std::string why;             ///< "best of 6 under led (direct): score 0.61, meets the target"
};
[[nodiscard]] nlohmann::json to_json(const InkChoice& choice);

/// The best row of a plan (its candidates already keep every fixed ink), as an InkChoice.
/// @return an invalid_input error when the plan has no rows
[[nodiscard]] Result<InkChoice> best_choice(const Plan& plan);

/// Render a scene for the chooser: every layer at `plan_size` (the image area scaled down to
/// kPlanDpi), brightened like the print. The camera is the print's (its aspect is the area's).
/// @param[in] layers  the recipe's layers, loaded (load_layers)
[[nodiscard]] Result<PlanScene> render_plan_scene(const recipe::Recipe& recipe, const std::vector<LoadedLayer>& layers,
                                                  const camera::Camera& camera, cv::Size plan_size);

/// From a recipe to its scene, the way print2d would see it: check_print_plan, load_layers, the
/// print's camera, render_plan_scene. Recipe errors are invalid_input (exit 2).
[[nodiscard]] Result<PlanScene> plan_scene_from_recipe(const recipe::Recipe& recipe, Progress& progress);

/// `ink = "auto"`: rank the recipe's free layers' inks (fixed ones kept) under the lights the print
/// is made for, with the separation it uses, and take the best. Groups that share an ink are
/// warned about (revealed together).
/// @param[in] image_area  the print's image area in pixels (the scene is rendered smaller)
/// @param[in] lights      the print's light set (the recipe's `lights`, resolved)
[[nodiscard]] Result<InkChoice> choose_inks(const recipe::Recipe& recipe, const std::vector<LoadedLayer>& layers,
                                            const camera::Camera& camera, cv::Size image_area,
                                            const optics::LightSet& lights, Progress& progress);

/// The image area's size at kPlanDpi (or the page's dpi when lower), at least 16 px a side.
[[nodiscard]] cv::Size plan_size_for(cv::Size image_area_px, int page_dpi);

}  // namespace ae::app
