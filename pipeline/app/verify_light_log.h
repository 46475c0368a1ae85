// SPDX-License-Identifier: GPL-2.0-or-later
// `edutainer verify PRINT_DIR --light-log LOG`: what the lights really did, replayed on the print.
// The log (an edutainer-sim or daemon light log, light_log.h) is cut into steady steps; each red,
// green or blue step's light, as the lamp emits it at the logged levels, is rendered on the page
// with the optical simulator, and the layers that light is meant to reveal must be revealed
// (IoU against their masks) with every other layer's ghost within the leak budget; the other
// channels of such a step must be exactly 0 (the daemon's promise: any leak brings back the
// hidden layers). Fades between steps are not judged. Only the page (print.png and the masks) is
// judged here: plain `edutainer verify` checks that the PDF and previews match it.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "firmware_iface/core/result.h"
#include "pipeline/app/light_log.h"
#include "pipeline/app/verify_dir.h"

namespace ae::app {

/// How far a step's steady time may be from the schedule's (issue 8 §5).
inline constexpr double kScheduleToleranceSeconds = 0.020;

struct LightLogCheck {
  std::filesystem::path log;
  /// The lamp that made the log: a device family or Modbus map (resolve_lamp). Default: the log's
  /// own "device"/"map" field, else the print's light set, each channel scaled by its level.
  std::optional<std::string> lamp;
  StepOptions steps;
  /// Expected steady seconds per step, in order; nullopt entries are not checked. The number of
  /// entries must equal the number of steady steps found.
  std::optional<std::vector<std::optional<double>>> schedule;
};

/// A schedule as typed: comma-separated milliseconds, `*` for a step whose time is not checked
/// ("4000,4000,*"). Each a finite number in (0, 10 years]; an empty list or entry is an error.
[[nodiscard]] Result<std::vector<std::optional<double>>> parse_schedule(std::string_view text);

struct StepVerdict {
  SteadyStep step;
  std::string light;                    ///< light_name(step.light): red, green, blue, white, off, rgb
  std::string light_used;               ///< the light it was rendered as ("red-led", "wirenboard-mrgb-red")
  std::vector<std::string> reveals;     ///< the layers this light is meant to reveal on this print
  bool judged = false;                  ///< rendered and measured (a red, green or blue step with layers)
  double iou = 0;                       ///< the worst IoU of `reveals` (judged steps)
  std::map<std::string, double> leaks;  ///< the worst ghost of each other layer (judged steps)
  std::vector<std::string> failures;    ///< why this step fails, if it does
  std::string note;                     ///< why a step was not judged ("white: not a reveal")
};

struct LightLogOutcome {
  std::string judged_under;  ///< "measured model, lamp wirenboard-mrgb (from --lamp)"
  std::vector<StepVerdict> steps;
  /// Every failing step's failures, prefixed "step 2 (4.500-8.500 s, green): ", and the log-wide ones
  /// (no steady step, a schedule of another length); pass only when empty.
  std::vector<std::string> failures;
  bool pass = false;
};

/// @return the outcome (failed steps are an outcome, not an error), or an error when the folder is
///         not a print folder, the log cannot be read or parsed (FILE:LINE), the lamp or lights do
///         not resolve, or the step options are out of range
[[nodiscard]] Result<LightLogOutcome> verify_light_log(const std::filesystem::path& dir,
                                                       const VerifyOverrides& overrides, const LightLogCheck& check);

/// One console line per step: "step 1  0.000-4.000 s (4.000 s)  red  reveals bones  IoU 1.000
/// leaks skin 0.012 vessels 0.003  ok".
[[nodiscard]] std::string format_step(const StepVerdict& step, std::size_t index);

}  // namespace ae::app
