// SPDX-License-Identifier: GPL-2.0-or-later
// report.json: what was printed (layers, meshes, camera, page) and how well each structure is
// revealed under simulated light, under both ink models. `edutainer verify` reads its file and
// layer lists back, never its figures or thresholds.
#pragma once

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "pipeline/app/layer_loader.h"
#include "pipeline/app/verification.h"
#include "pipeline/print/page.h"
#include "pipeline/camera/camera.h"
#include "pipeline/recipe/recipe.h"

namespace ae::app {

/// The report of a print run.
/// @param[in] files     the outputs of the set, report.json aside (verify checks each)
/// @param[in] warnings  every warning the run printed (the recipe's and the loaders')
[[nodiscard]] nlohmann::json make_report(const recipe::Recipe& recipe, const std::vector<LoadedLayer>& layers,
                                         const camera::Camera& camera, const print::PageLayout& layout,
                                         const Verdicts& verdicts, double seconds, const std::vector<std::string>& files,
                                         const std::vector<std::string>& warnings);

}  // namespace ae::app
