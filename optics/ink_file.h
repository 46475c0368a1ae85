// SPDX-License-Identifier: GPL-2.0-or-later
// An ink file: a calibrated measured model as TOML, written by `edutainer calibrate` and read by
// `lights = FILE`. It holds, per light, the eight Neugebauer primaries (relative luminance,
// paper = 1) and optionally the fitted Yule–Nielsen n and tone value increase, plus where the
// numbers came from. Read through common/config, so every error is "FILE:LINE:COL: KEY: what".
//
//   version = 1
//   name = "inks-2026-12"
//   label = "our LEDs on our paper"
//   provenance = "edutainer calibrate: 3 photos of chart v1"
//   [[light]]
//   name = "red-led"
//   label = "red LED (630 nm)"
//   reveals = "red"                 # red | green | blue, each at most once
//   primaries = { paper = 1, C = 0.038, M = 0.948, Y = 0.937, MY = 0.886, CY = 0.037, CM = 0.037, CMY = 0.036 }
//   yule_nielsen_n = 1.6            # optional, 1–10
//   tvi_at_50 = [0.12, 0.14, 0.10]  # optional, C, M, Y, each −0.5–0.5
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "firmware_iface/core/result.h"
#include "optics/light_set.h"

namespace ae::optics {

/// The format version format_ink_file writes and read_ink_file accepts.
inline constexpr int kInkFileVersion = 1;

/// Upper bound of a primary: an ink patch may read a little brighter than bare paper (measurement
/// noise, optical brighteners), never much; values above are a mistake (a percentage, a raw count).
inline constexpr double kMaxPrimary = 1.2;

/// Parses an ink file's text. `source` names the file in errors.
/// Refuses (invalid_input, at the key): a missing or unknown key, a missing primary, NaN/inf,
/// a primary < 0 or > kMaxPrimary, paper ≠ 1 (primaries are relative to paper: the file must be
/// normalised, not silently rescaled), a `reveals` other than red/green/blue or given twice,
/// duplicate light names, no light at all, an unknown version.
/// The set's name is the file's `name`; each light's primaries_source is "SOURCE: provenance".
[[nodiscard]] Result<LightSet> parse_ink_file(std::string_view text, const std::string& source);

/// Reads and parses an ink file (a folder, FIFO or missing file is refused by the one reader).
[[nodiscard]] Result<LightSet> read_ink_file(const std::filesystem::path& file);

/// The ink file for `set` (lights in red, green, blue order, numbers in their shortest exact
/// form, so parse_ink_file gives the same set back). `provenance` replaces the set's own.
/// Writing it is the caller's (pipeline/print's write_file_atomically: optics writes no files).
[[nodiscard]] std::string format_ink_file(const LightSet& set, std::string_view provenance);

}  // namespace ae::optics
