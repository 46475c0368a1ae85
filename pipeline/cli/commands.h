// SPDX-License-Identifier: GPL-2.0-or-later
// The edutainer subcommands as plain functions (flags in, text out, exit code back), so main()
// only parses arguments and tests can call them. Results go to `out`, errors to `err`; the exit
// codes are common/exit_codes.h's: 0 ok, 1 failure, 2 usage or input error, 3 check failed.
#pragma once

#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "firmware_iface/core/result.h"
#include "pipeline/app/progress.h"
#include "pipeline/recipe/recipe.h"

namespace ae::cli {

/// The values a flag accepts, written once: help texts and validation both use these.
[[nodiscard]] const std::vector<std::string>& view_choices();        // anterior, posterior, ...
[[nodiscard]] const std::vector<std::string>& projection_choices();  // orthographic, perspective
[[nodiscard]] const std::vector<std::string>& page_choices();        // A4, A3, Letter
[[nodiscard]] const std::vector<std::string>& orientation_choices(); // portrait, landscape
[[nodiscard]] const std::vector<std::string>& backend_choices();     // gl, cpu
[[nodiscard]] const std::vector<std::string>& ink_choices();         // cyan, magenta, ...
[[nodiscard]] const std::vector<std::string>& model_choices();       // ideal, measured
/// "a | b | c", for help texts and messages.
[[nodiscard]] std::string choices_text(const std::vector<std::string>& choices);

struct Print2dFlags {
  std::string recipe;
  std::string out;
  std::vector<std::string> layers;
  std::string view, projection, page, orientation, backend, title, attribution;
  std::string lights;  // empty: the recipe's (default "led"); a file is relative to the working folder
  std::optional<int> dpi;
  std::optional<double> margin_mm, decimate_ratio;
  bool crop_marks = false;
  bool markers = false;  // --markers: ArUco markers in the margins, for photocheck
  bool strict = false;
  bool quiet = false;
};

struct VerifyFlags {
  std::string dir;
  std::string model;   // empty: verify's default
  std::string lights;  // empty: the set report.json names if built-in or a device, else "led"
  std::optional<double> min_iou, max_leak;
  /// --light-log: judge the page under each steady step of this light log instead (and the rest below).
  std::string light_log;
  std::string lamp;            // --lamp: a device family or Modbus map; empty: the log's, else the print's lights
  std::string schedule_check;  // --schedule-check: "4000,4000,*" expected steady ms per step; empty: none
  std::optional<double> step_tolerance;  // --step-tolerance (default 0.01)
  std::optional<double> min_step_ms;     // --min-step-ms (default 500)
};

/// The recipe the flags describe: flags given alongside a recipe override its values; without a
/// recipe they are the recipe. Validated (recipe::validate_recipe) after the overrides.
[[nodiscard]] Result<recipe::Recipe> recipe_from_flags(const Print2dFlags& flags);

/// `edutainer print2d`: 0, 1 (the run failed), 2 (bad flags or recipe), 3 (--strict and the
/// reveal check fails).
[[nodiscard]] int run_print2d_command(const Print2dFlags& flags, app::Progress& progress, std::ostream& out,
                                      std::ostream& err);

/// `edutainer verify`: 0, 1, 2 (not a print folder, bad flags, a bad light log), 3 (the check fails;
/// with --light-log: a step fails, each named on `err`).
[[nodiscard]] int run_verify_command(const VerifyFlags& flags, std::ostream& out, std::ostream& err);

}  // namespace ae::cli
