// SPDX-License-Identifier: GPL-2.0-or-later
// The verification policy of a print set: which light sets judge it, under which ink model, with
// which pass bars. print2d and verify both ask here, so the two can never disagree; what counts as
// revealed and as a leak for one light set is optics::verify_print's (optics/README.md).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "firmware_iface/core/result.h"
#include "optics/verify.h"

namespace ae::app {

/// The pass bars `edutainer verify` uses unless its flags say otherwise. Never read back from a
/// report: a check takes its bars from its own side.
[[nodiscard]] optics::Thresholds default_thresholds();

/// The model `edutainer verify` judges by unless --model says otherwise (the recipe's default).
[[nodiscard]] optics::InkModelKind default_model();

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

}  // namespace ae::app
