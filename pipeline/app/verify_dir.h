// SPDX-License-Identifier: GPL-2.0-or-later
// `edutainer verify DIR`: re-check a print set from its own files, without re-rendering it, so a
// print can be checked by a person or by CI. It trusts nothing it checks: report.json only says
// which layers (name, ink) the set has; the pass bars are verify's own defaults or its flags; the
// reveal figures are recomputed from print.png and the masks; print.pdf's CMYK image must match
// print.png and every preview must match the page painted again under its light. Every file is
// read from inside the folder only (plain names, no symlink out, regular files).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <opencv2/core/mat.hpp>

#include "firmware_iface/core/result.h"
#include "optics/ink_model.h"
#include "optics/light_set.h"
#include "optics/verify.h"

namespace ae::app {

struct VerifyOverrides {
  std::optional<optics::InkModelKind> model;   // default: default_model()
  /// The lights to judge under (a resolve_light_set spec; files relative to the working folder).
  /// Default: the set report.json names, when it is a built-in set or a device family or map
  /// (which lights a sheet is for is its stated purpose, not a figure verify trusts), else "led".
  std::optional<std::string> lights;
  /// Where device families and spectra are found (tests point these at their own folders).
  std::optional<std::filesystem::path> devices_dir, spectra_dir;
  std::optional<double> min_iou;               // default: default_thresholds()
  std::optional<double> max_leak;
};

struct VerifyOutcome {
  optics::InkModelKind model = optics::InkModelKind::ideal;
  /// What judged it: describe_judging ("measured model under led: LEDs (630, 525, 460 nm)").
  std::string judged_under;
  /// The name of the light set used.
  std::string lights;
  /// The reveal verdict, with a failure added for each output that is missing, unreadable or does
  /// not match the page ("print.pdf does not match print.png: ..."); pass only when none.
  optics::Verdict verdict;
  /// A net folder (one with net.obj, see verify_net_dir.h): the net check's figures, printed
  /// instead of the reveal table; the verdict then holds only its pass and failures. Empty for a print.
  std::string net_summary;
};

/// A print folder's page and layers as verify reads them, nothing judged yet: report.json (its
/// layers' names and inks only), print.png and each mask-NAME.png, every file from inside the
/// folder only.
struct PrintFolder {
  nlohmann::json report;
  cv::Mat rgb8;                           ///< print.png, 8-bit RGB
  cv::Mat cmy;                            ///< its ink amounts (CV_32FC3), as printed (markers included)
  std::vector<optics::LayerSpec> layers;  ///< names, inks and binary masks
  std::vector<std::string> problems;      ///< report.json listing files verify cannot check
};

/// @return the folder, or verify_print_dir's errors for what is not a print folder
[[nodiscard]] Result<PrintFolder> read_print_folder(const std::filesystem::path& dir);

/// Erase the photocheck markers report.json lists (dark under every light, in no layer) from
/// `folder.cmy`, before judging it. An error when the report's markers or page dpi are malformed.
[[nodiscard]] Status erase_report_markers(const std::filesystem::path& dir, PrintFolder& folder);

/// The light set a folder is judged under: overrides.lights, else the set report.json names when
/// it is a built-in set or a device, else "led" (see VerifyOverrides::lights).
[[nodiscard]] Result<optics::LightSet> judging_lights(const PrintFolder& folder, const VerifyOverrides& overrides);

/// verify's pass bars: default_thresholds() with the overrides applied.
[[nodiscard]] optics::Thresholds judging_thresholds(const VerifyOverrides& overrides);

/// @return the outcome (a failed check is an outcome, not an error), or an invalid_input /
///         not_found error when `dir` is not a print folder: no or bad report.json, no print.png,
///         a mask path outside the folder, thresholds outside [0, 1], lights that do not resolve
/// A folder with net.obj is an unfold or papercraft folder: it goes to verify_net_dir instead.
[[nodiscard]] Result<VerifyOutcome> verify_print_dir(const std::filesystem::path& dir, const VerifyOverrides& overrides);

}  // namespace ae::app
