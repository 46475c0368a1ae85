// SPDX-License-Identifier: GPL-2.0-or-later
// `edutainer unfold MESH --out DIR [--page A4|A3|Letter] [--margin MM] [--tab MM] [--scale S]
// [--single-piece]`: a closed mesh to a print-ready papercraft net (pipeline/app/unfold.h).
#pragma once

#include <iosfwd>
#include <optional>
#include <string>

#include "firmware_iface/core/result.h"
#include "pipeline/app/progress.h"
#include "pipeline/app/unfold.h"

namespace ae::cli {

struct UnfoldFlags {
  std::string mesh;
  std::string out;
  std::string page = "A4";
  std::optional<double> margin_mm;  // --margin, default 10
  std::optional<double> tab_mm;     // --tab, default 5
  std::optional<double> scale;      // --scale, default 1
  bool single_piece = false;
  bool quiet = false;
};

/// Limits of the numbers a user types (inclusive unless said).
inline constexpr double kMaxMarginMm = 100;
inline constexpr double kMaxTabMm = 50;
inline constexpr double kMaxScale = 1000;

/// The run the flags describe. Errors (invalid_input) name the flag and the value: "--tab: nan is
/// not a finite number", "--scale: 0 is out of range (0 < S <= 1000)", "--page: unknown page ...".
[[nodiscard]] Result<app::UnfoldRun> unfold_run_from_flags(const UnfoldFlags& flags);

/// `edutainer unfold`: 0, 1 (the run failed), 2 (bad flags, a mesh that cannot be read or unfolded).
/// Lists the files written on `out` unless quiet.
[[nodiscard]] int run_unfold_command(const UnfoldFlags& flags, const app::Unfolder& unfolder, app::Progress& progress,
                                     std::ostream& out, std::ostream& err);

}  // namespace ae::cli
