// SPDX-License-Identifier: GPL-2.0-or-later
// report.json: what was printed (layers, meshes, camera, page) and how well each structure is
// revealed under simulated light, under both ink models. `edutainer verify` reads it back.
#pragma once

#include <nlohmann/json.hpp>

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "firmware_iface/core/result.h"
#include "pipeline/app/layer_loader.h"
#include "pipeline/print/page.h"
#include "pipeline/camera/camera.h"
#include "pipeline/recipe/recipe.h"
#include "optics/verify.h"

namespace ae::app {

/// The verdicts a print set reports: block dyes under ideal filters, and measured ink cross-talk
/// under the product's LEDs and under theatre gels.
struct Verdicts {
  optics::Verdict ideal;         // ideal red, green, blue block filters
  optics::Verdict measured_led;  // red-led, green-led, blue-led (the lamps the daemon drives)
  optics::Verdict measured_gel;  // Lee 106, 139, 119 gels over a white lamp
  /// The verdict that decides pass or fail: ideal, or measured under the LEDs.
  [[nodiscard]] const optics::Verdict& judged(optics::InkModelKind model) const {
    return model == optics::InkModelKind::ideal ? ideal : measured_led;
  }
};

/// The light set a model is judged under: ideal filters, or the LEDs for the measured model.
[[nodiscard]] std::vector<std::string> judging_lights(optics::InkModelKind model);

/// Verify a print (C, M, Y image) under one model and light set.
[[nodiscard]] Result<optics::Verdict> verify_under(const cv::Mat& cmy, const std::vector<optics::LayerSpec>& layers,
                                                   optics::InkModelKind model, const std::vector<std::string>& lights,
                                                   const optics::Thresholds& thresholds);

/// The light-independent part of the Verdicts' checks (optics::prepare_print), keeping only the
/// figures (no revealed images), as verification_jobs wants it.
[[nodiscard]] Result<optics::PreparedPrint> prepare_verification(const cv::Mat& cmy,
                                                                 const std::vector<optics::LayerSpec>& layers);

/// The three verifications of Verdicts as independent jobs, each filling its member of `out`, for
/// a caller that runs them alongside other work. `print` and `out` must outlive the jobs.
/// @param[in] print  made by prepare_verification
[[nodiscard]] std::vector<std::function<Status()>> verification_jobs(const optics::PreparedPrint& print,
                                                                     const optics::Thresholds& thresholds, Verdicts& out);

/// Verify a print under every model and light set of Verdicts.
[[nodiscard]] Result<Verdicts> verify_all(const cv::Mat& cmy, const std::vector<optics::LayerSpec>& layers,
                                          const optics::Thresholds& thresholds);

[[nodiscard]] nlohmann::json make_report(const recipe::Recipe& recipe, const std::vector<LoadedLayer>& layers,
                                         const camera::Camera& camera, const print::PageLayout& layout,
                                         const Verdicts& verdicts, double seconds);

/// Write a small text file (the caller stages it under a temporary name).
[[nodiscard]] Status write_text_file(const std::filesystem::path& file, const std::string& text);

}  // namespace ae::app
