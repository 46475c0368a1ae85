// SPDX-License-Identifier: GPL-2.0-or-later
// `edutainer print2d`: recipe in, a complete print set out. The data flow:
//   layers -> meshes -> camera fitted to all -> each layer rendered (every nested surface) ->
//   brightened to one pure ink tone -> multiplied -> page image (C, M, Y) -> PDF (DeviceCMYK,
//   K = 0) + PNG + per-filter previews + masks -> optical verification -> report.json,
// all staged under temporary names and renamed together at the end.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "firmware_iface/core/result.h"
#include "optics/light_set.h"
#include "optics/verify.h"
#include "pipeline/app/progress.h"
#include "pipeline/print/page.h"
#include "pipeline/recipe/recipe.h"

namespace ae::app {

struct Print2dResult {
  std::filesystem::path out_dir;
  std::vector<std::string> files;     // names written in out_dir
  optics::Verdict verdict;            // judged with the recipe's model, lights and thresholds
  std::string judged_under;           // "led: LEDs (630, 525, 460 nm)", or the ideal filters
  double seconds = 0;
};

/// What can be checked of a recipe before any work: the page, the layers (names usable as file
/// names, unique, inked), the verify thresholds, the view's numbers, and that the legend fits its
/// strip, and the lights it is made for. run_print2d starts with it.
struct PrintPlan {
  print::PageLayout layout;
  optics::LightSet lights;  ///< the recipe's `lights`, resolved once (files and catalogue read here)
};
/// @return the page layout and the lights, or an invalid_input error (exit 2)
[[nodiscard]] Result<PrintPlan> check_print_plan(const recipe::Recipe& recipe);

/// Make the print set of `recipe` in `out_dir` (created if missing). On failure nothing in
/// out_dir is changed: earlier outputs stay as they were, no partial file is left. On success the
/// set replaces the previous one (OutputSet): files of an earlier run that this one does not
/// write (masks of renamed layers) are removed; report.json lists the files of the set.
[[nodiscard]] Result<Print2dResult> run_print2d(const recipe::Recipe& recipe, const std::filesystem::path& out_dir,
                                                Progress& progress);

}  // namespace ae::app
