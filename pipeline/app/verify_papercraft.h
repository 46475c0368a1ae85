// SPDX-License-Identifier: GPL-2.0-or-later
// `edutainer verify DIR` for a papercraft folder: the reveal figures recomputed from the files
// alone (the lit render PNGs, silhouette.png, mask-<layer>.png, wrapped-<layer>.png and the
// layers of report.json), judged by the caller's thresholds, and compared with what report.json
// claims. The renders are decoded back to luminance (the channel of the light's colour, sRGB
// decoded); the figures are papercraft::reveal_figures', the same function the run used.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "firmware_iface/core/result.h"
#include "pipeline/papercraft/lit_render.h"

namespace ae::app {

struct PapercraftVerification {
  papercraft::RevealFigures external, internal;  // recomputed from the files
  /// Not revealed, leaks, and every disagreement with report.json ("report.json claims bones IoU
  /// 0.97 under red-led (internal), the files give 0.41").
  std::vector<std::string> failures;
  bool pass = false;
};

/// A folder papercraft wrote: report.json has a "lit_renders" object.
[[nodiscard]] bool is_papercraft_dir(const std::filesystem::path& dir);

/// Recompute and judge the lit renders of a papercraft folder.
/// @param[in] thresholds  the pass bars (never read from the report)
/// @return the verification (pass or not), or an error naming the missing or malformed file
///         (invalid_input / not_found: exit 2)
[[nodiscard]] Result<PapercraftVerification> verify_papercraft_dir(const std::filesystem::path& dir,
                                                                   const papercraft::RevealThresholds& thresholds);

/// The same as a Status: ok when it passes, else a check_failed-like error listing the failures
/// (ErrorKind::failed; the caller maps it to exit 3).
[[nodiscard]] Status check_papercraft_dir(const std::filesystem::path& dir,
                                          const papercraft::RevealThresholds& thresholds);

}  // namespace ae::app
