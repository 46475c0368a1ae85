// SPDX-License-Identifier: GPL-2.0-or-later
// `edutainer plan RECIPE [--lights led,gel,...] [--json]`: which structure on which ink, under
// which lights, with which separation, reveals this scene best (pipeline/app/plan.h, docs/plan.md).
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "firmware_iface/core/result.h"
#include "optics/light_set.h"
#include "pipeline/app/light_sets.h"
#include "pipeline/app/plan.h"
#include "pipeline/app/progress.h"

namespace ae::cli {

struct PlanFlags {
  std::string recipe;
  std::vector<std::string> lights;  ///< light set specs; empty: plan_default_light_sets()
  bool json = false;
  bool quiet = false;  ///< no progress output (main() reads it)
};

/// The light sets `plan` ranks when --lights is not given: the built-in LEDs and gels, then every
/// catalogue family with emission data (app::catalogue_light_sets). Without the catalogue or the
/// ink spectra the families are left out and `note` says why.
[[nodiscard]] std::vector<optics::LightSet> plan_default_light_sets(const app::LightSources& sources,
                                                                    std::string& note);

/// A light set by the spec a user types (app::resolve_light_set: led, gel, ideal, a device family
/// or Modbus map, FILE.csv, FILE.toml). Empty or unknown: an invalid_input error listing the known ones.
[[nodiscard]] Result<optics::LightSet> resolve_plan_light_set(const std::string& spec,
                                                              const app::LightSources& sources);

/// The two tables (the ranking, then "which lamp should I buy"), as `plan` prints them.
void print_plan(std::ostream& out, const app::Plan& plan, const std::string& recipe_assignment);

/// `edutainer plan`: 0 (the table is printed, whatever it says), 1 (the run failed), 2 (bad
/// flags, an unknown light set, a recipe that cannot be read, no grouping exists).
[[nodiscard]] int run_plan_command(const PlanFlags& flags, app::Progress& progress, std::ostream& out,
                                   std::ostream& err);

}  // namespace ae::cli
