// SPDX-License-Identifier: GPL-2.0-or-later
// `edutainer papercraft RECIPE --out DIR`, or without a recipe the --layer flags of print2d plus
// --triangles, --offset, --page, --margin, --tab, --single-piece: a foldable 3D model with its lit
// renders (pipeline/app/papercraft.h; README, "edutainer papercraft").
#pragma once

#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "firmware_iface/core/result.h"
#include "pipeline/app/progress.h"
#include "pipeline/cli/commands.h"
#include "pipeline/recipe/recipe.h"

namespace ae::cli {

struct PapercraftFlags {
  Print2dFlags print;  // recipe, --out, --layer, --view, --projection, --lights, --title, --quiet (page keys unused)
  std::optional<int> triangles, dpi;
  std::optional<double> offset_mm, margin_mm, tab_mm, time_budget_s;
  std::optional<std::int64_t> seed;
  std::string page;  // the net's sheet: A4, A3, Letter
  bool single_piece = false;
  bool strict = false;  // exit 3 when a structure is not revealed in the lit renders
};

/// The recipe the flags describe (print2d's recipe_from_flags, then the [papercraft] overrides),
/// validated again after the overrides.
[[nodiscard]] Result<recipe::Recipe> papercraft_recipe_from_flags(const PapercraftFlags& flags);

/// `edutainer papercraft`: 0, 1 (the run failed), 2 (bad flags, recipe or mesh), 3 (--strict and a
/// structure is not revealed).
[[nodiscard]] int run_papercraft_command(const PapercraftFlags& flags, app::Progress& progress, std::ostream& out,
                                         std::ostream& err);

}  // namespace ae::cli
