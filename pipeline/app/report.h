// SPDX-License-Identifier: GPL-2.0-or-later
// report.json: what was printed (layers, meshes, camera, page) and how well each structure is
// revealed under simulated light, under both ink models. `edutainer verify` reads it back.
#pragma once

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <vector>

#include "firmware_iface/core/result.h"
#include "pipeline/app/layer_loader.h"
#include "pipeline/print/page.h"
#include "pipeline/scene/camera.h"
#include "pipeline/scene/recipe.h"
#include "sim/optics/verify.h"

namespace ae::app {

struct Verdicts {
  optics::Verdict ideal;     // block dyes under ideal red, green, blue filters
  optics::Verdict measured;  // cross-talk of real process inks under the product's LEDs
};

/// The light that reveals each layer: ideal filters for the ideal model, LEDs for the measured one.
[[nodiscard]] Result<std::map<std::string, optics::Light>> lights_for_layers(const std::vector<optics::LayerSpec>& layers,
                                                                             optics::InkModelKind model);

/// Verify a print (C, M, Y image) under both models.
[[nodiscard]] Result<Verdicts> verify_both_models(const cv::Mat& cmy, const std::vector<optics::LayerSpec>& layers,
                                                  const optics::Thresholds& thresholds);

[[nodiscard]] nlohmann::json make_report(const scene::Recipe& recipe, const std::vector<LoadedLayer>& layers,
                                         const scene::Camera& camera, const print::PageLayout& layout,
                                         const Verdicts& verdicts, double seconds);

/// Write a small text file (the caller stages it under a temporary name).
[[nodiscard]] Status write_text_file(const std::filesystem::path& file, const std::string& text);

}  // namespace ae::app
