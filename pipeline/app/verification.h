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
#include "optics/light_set.h"
#include "optics/verify.h"

namespace ae::app {

/// The pass bars `edutainer verify` uses unless its flags say otherwise. Never read back from a
/// report: a check takes its bars from its own side.
[[nodiscard]] optics::Thresholds default_thresholds();

/// The model `edutainer verify` judges by unless --model says otherwise (the recipe's default):
/// measured, because that is what people will see.
[[nodiscard]] optics::InkModelKind default_model();

/// The verdicts a print set reports: the measured model under the lights the print is made for
/// (the recipe's `lights`), and the ideal model (block dyes under block filters) beside it for
/// reference. The gel set is no longer judged alongside: a print made for gels says
/// `lights = "gel"`, and then the gels judge it.
struct Verdicts {
  optics::Verdict measured;  // measured cross-talk under `lights`
  optics::Verdict ideal;     // ideal red, green, blue block filters (reference)
  optics::LightSet lights;   // the set `measured` is judged under ("led", "blink1", a file)
  /// The verdict that decides pass or fail, the exit code and --strict.
  [[nodiscard]] const optics::Verdict& judged(optics::InkModelKind model) const {
    return model == optics::InkModelKind::ideal ? ideal : measured;
  }
};

/// The light set a model is judged under: the ideal block filters for the ideal model, else
/// `lights` itself.
[[nodiscard]] const optics::LightSet& judging_set(optics::InkModelKind model, const optics::LightSet& lights);

/// What judged a verdict, for the console: "measured model under led: LEDs (630, 525, 460 nm)"
/// or "ideal model under the ideal block filters".
[[nodiscard]] std::string describe_judging(optics::InkModelKind model, const optics::LightSet& lights);

/// Verify a print (C, M, Y image) under one model and light set.
[[nodiscard]] Result<optics::Verdict> verify_under(const cv::Mat& cmy, const std::vector<optics::LayerSpec>& layers,
                                                   optics::InkModelKind model, const optics::LightSet& lights,
                                                   const optics::Thresholds& thresholds);

/// The light-independent part of the Verdicts' checks (optics::prepare_print), keeping only the
/// figures (no revealed images), as verification_jobs wants it. The measured model is the one the
/// print was separated for (optics::sheet_model of `lights`: dot gain, or the calibration's fit).
[[nodiscard]] Result<optics::PreparedPrint> prepare_verification(const cv::Mat& cmy,
                                                                 const std::vector<optics::LayerSpec>& layers,
                                                                 const optics::LightSet& lights);

/// The two verifications of Verdicts (measured under `lights`, ideal) as independent jobs, each
/// filling its member of `out`, for a caller that runs them alongside other work. `print`,
/// `lights` and `out` must outlive the jobs.
/// @param[in] print  made by prepare_verification
[[nodiscard]] std::vector<std::function<Status()>> verification_jobs(const optics::PreparedPrint& print,
                                                                     const optics::LightSet& lights,
                                                                     const optics::Thresholds& thresholds,
                                                                     Verdicts& out);

/// Verify a print under both models of Verdicts.
[[nodiscard]] Result<Verdicts> verify_all(const cv::Mat& cmy, const std::vector<optics::LayerSpec>& layers,
                                          const optics::LightSet& lights, const optics::Thresholds& thresholds);

}  // namespace ae::app
