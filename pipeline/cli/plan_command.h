// SPDX-License-Identifier: GPL-2.0-or-later
// `edutainer plan RECIPE [--lights led,gel,...] [--json]`: which structure on which ink, under
// which lights, with which separation, reveals this scene best (pipeline/app/plan.h, docs/plan.md).
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "firmware_iface/core/result.h"
#include "optics/light_set.h"
#include "pipeline/app/plan.h"
#include "pipeline/app/progress.h"

namespace ae::cli {

struct PlanFlags {
  std::string recipe;
  std::vector<std::string> lights;  ///< empty: plan_default_light_sets()
  bool json = false;
  bool quiet = false;  ///< no progress output (main() reads it)
};

/// The light sets `plan` ranks when --lights is not given: the built-in LEDs and gels, then
/// every catalogue family where the build knows them.
[[nodiscard]] std::vector<std::string> plan_default_light_sets();

/// A light set by the name a user types (built-in: led, gel, ideal; a catalogue family where
/// the build knows them). Unknown or empty names: an invalid_input error listing the known ones.
[[nodiscard]] Result<optics::LightSet> resolve_plan_light_set(const std::string& name);

/// The two tables (the ranking, then "which lamp should I buy"), as `plan` prints them.
void print_plan(std::ostream& out, const app::Plan& plan, const std::string& recipe_assignment);

/// `edutainer plan`: 0 (the table is printed, whatever it says), 1 (the run failed), 2 (bad
/// flags, an unknown light set, a recipe that cannot be read, no grouping exists).
[[nodiscard]] int run_plan_command(const PlanFlags& flags, app::Progress& progress, std::ostream& out,
                                   std::ostream& err);

}  // namespace ae::cli
