// SPDX-License-Identifier: GPL-2.0-or-later
// report.json: what was printed (layers, meshes, camera, page) and how well each structure is
// revealed under simulated light, under both ink models. `edutainer verify` reads its file and
// layer lists back, never its figures or thresholds.
#pragma once

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "optics/light_set.h"
#include "optics/separation.h"
#include "pipeline/app/layer_loader.h"
#include "pipeline/app/verification.h"
#include "pipeline/camera/camera.h"
#include "pipeline/print/page.h"
#include "pipeline/recipe/recipe.h"

namespace ae::app {

/// A compensated separation as print2d made it (optics/separation.h).
struct SeparationOutcome {
  optics::Separation separation;
  optics::SeparationApplied applied;
  double seconds = 0;  ///< coverage scan, pedestal search, table and lookup
};

/// report.json's "separation": {mode, lights {set, label, red, green, blue}, model, and when
/// compensated: pedestal {c, m, y}, min_contrast, max_pedestal, contrast and background
/// {red, green, blue}, meets_request, unreachable {table, needed_entries, pixels}, grid, build_seconds,
/// seconds}.
/// @param[in] outcome  null for a direct print
[[nodiscard]] nlohmann::json separation_report(const recipe::Recipe& recipe, const optics::LightSet& lights,
                                               const SeparationOutcome* outcome);

/// The report of a print run.
/// @param[in] files     the outputs of the set, report.json aside (verify checks each)
/// @param[in] warnings  every warning the run printed (the recipe's and the loaders')
/// @param[in] separation  from separation_report
[[nodiscard]] nlohmann::json make_report(const recipe::Recipe& recipe, const std::vector<LoadedLayer>& layers,
                                         const camera::Camera& camera, const print::PageLayout& layout,
                                         const Verdicts& verdicts, double seconds,
                                         const std::vector<std::string>& files,
                                         const std::vector<std::string>& warnings, const nlohmann::json& separation);

}  // namespace ae::app
