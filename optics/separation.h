// SPDX-License-Identifier: GPL-2.0-or-later
// Cross-talk-compensated separation (illuminant-multiplexed printing, Sharma et al., Xerox
// 2003–2005; issue 7 §2): process-ink amounts chosen per pixel so that under each light of a set
// only the layer meant for it remains. Under light l the print's density is to be
//   D_l(c, m, y) = D_bg,l + a_l · log10 k_l,     D = −log10 L (paper = 1),
// with a_l the coverage meant for l (the direct composite's C, M or Y amount), D_bg,l the density of
// a uniform pedestal tint and k_l the contrast asked for that light. Every other layer cancels.
// The inverse of the forward model (ink_model.h: Neugebauer, Demichel weights, Yule–Nielsen n,
// dot gain) is precomputed on an N³ grid of coverages; a pixel is then a trilinear lookup.
// Pure maths and one image pass; the caller decides which lights and model (optics/README.md).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "firmware_iface/core/result.h"
#include "optics/ink_model.h"
#include "optics/light_set.h"

namespace ae::optics {

/// Light order of every per-light array here: red, green, blue (= the C, M, Y channels they reveal).
inline constexpr std::array<const char*, 3> kSeparationPrimaries = {"red", "green", "blue"};

/// Which cells of the coverage cube a print uses: the pedestal only has to make these reachable.
/// Cell (i_r, i_g, i_b) of a grid of N entries per axis spans coverages [i/(N−1), (i+1)/(N−1)]
/// per axis and is at index (i_b · (N−1) + i_g) · (N−1) + i_r.
struct CoverageUse {
  int grid = 0;
  std::vector<std::uint8_t> cells;  ///< (N−1)³ flags, 1 = some pixel lies in the cell
};

/// The cells a direct composite uses (coverages clamped to [0, 1]), rows in parallel.
/// @param[in] cmy  CV_32FC3 (C, M, Y) = coverages meant for red, green, blue
/// @return invalid_input for an empty or non-CV_32FC3 image, NaN, or a grid outside [2, 129]
[[nodiscard]] Result<CoverageUse> coverage_use(const cv::Mat& cmy, int grid);

struct SeparationOptions {
  /// The contrast asked under each light: background ÷ a layer's luminance at full coverage, in (1, 100].
  std::array<double, 3> min_contrast{2.0, 2.0, 2.0};
  /// The largest amount of each ink the pedestal may hold, in [0, 1].
  double max_pedestal = 0.6;
  /// Pedestal search step per ink, in (0, 1].
  double pedestal_step = 0.025;
  /// Table entries per axis, N in [2, 129] (N³ entries).
  int grid = 33;
  /// An entry is reached when every light's density is within this of its target, in (0, 0.5].
  double tolerance = 0.01;
};

/// The inverse table and what it achieves. Entry (i_r, i_g, i_b), for coverages a_l = i_l / (N − 1),
/// is at index (i_b · N + i_g) · N + i_r.
struct Separation {
  std::string light_set;              ///< the set's name, e.g. "led"
  std::string light_set_label;        ///< e.g. "LEDs (630, 525, 460 nm)"
  std::array<std::string, 3> lights;  ///< the lights' names, red, green, blue
  InkModelKind kind = InkModelKind::measured;
  ModelOptions model;
  int grid = 0;
  std::array<double, 3> pedestal{};    ///< C, M, Y amounts of the background tint
  std::array<double, 3> background{};  ///< pedestal luminance ÷ paper under each light
  std::array<double, 3> contrast_asked{};
  std::array<double, 3> contrast_target{};  ///< the k_l the table was solved for (asked, or less when unreachable)
  std::array<double, 3> contrast{};         ///< reached: background ÷ luminance of the table's entry for a_l = 1 alone
  std::vector<cv::Vec3f> table;             ///< C, M, Y per entry
  std::vector<std::uint8_t> reached;        ///< per entry: 1 when within tolerance
  double unreachable_entries = 0;           ///< fraction of entries not reached
  /// Fraction of the needed entries (corners of the used cells; all without a CoverageUse) not reached.
  double unreachable_needed = 0;
  double build_seconds = 0;

  /// True when the asked contrast was reached on every light with every needed entry reachable.
  [[nodiscard]] bool meets_request() const;
};

/// The separation for a light set: the smallest pedestal, in the order (1) least total ink
/// c0 + m0 + y0, (2) lightest mean background, on a grid of `pedestal_step` up to `max_pedestal`,
/// whose table reaches `min_contrast` on every light with every needed entry reachable (the corners
/// of the cells `use` marks, or the whole cube without `use`). If none does, the
/// largest contrast (every light's log k scaled by one factor) for which a pedestal exists, with the
/// shortfall visible in `contrast` vs `contrast_asked`.
/// @return invalid_input errors naming the value for bad options or model options, a set missing a
///         red, green or blue light; an error naming the lights and contrasts when no pedestal reaches
///         even contrast 1.05
/// @param[in] use  from coverage_use (any grid), or null: every coverage is needed
[[nodiscard]] Result<Separation> build_separation(const LightSet& lights, InkModelKind kind, const ModelOptions& model,
                                                  const SeparationOptions& options = {},
                                                  const CoverageUse* use = nullptr);

/// The table for a given pedestal (C, M, Y in [0, 1]) and contrast per light (in (1, 100]), no search.
/// `options.min_contrast`, `max_pedestal` and `pedestal_step` are not used.
[[nodiscard]] Result<Separation> build_separation_table(const LightSet& lights, InkModelKind kind,
                                                        const ModelOptions& model,
                                                        const std::array<double, 3>& pedestal,
                                                        const std::array<double, 3>& contrast,
                                                        const SeparationOptions& options = {});

/// Ink amounts for coverages (a_r, a_g, a_b) in [0, 1] (clamped): the table's trilinear interpolation.
[[nodiscard]] cv::Vec3f separate_pixel(const Separation& separation, const cv::Vec3f& coverage);

struct SeparationApplied {
  std::size_t pixels = 0;
  /// Pixels whose table cell has an unreachable corner: their densities may miss the target.
  std::size_t unreachable_pixels = 0;
  [[nodiscard]] double unreachable_fraction() const {
    return pixels == 0 ? 0.0 : double(unreachable_pixels) / double(pixels);
  }
};

/// Replace each pixel's coverages by the separation's ink amounts, rows in parallel.
/// @param[in,out] cmy  CV_32FC3; in: the direct composite (C, M, Y = coverages meant for red, green,
///                     blue); out: the compensated C, M, Y amounts (may be a view into a page)
/// @return an error for an empty or non-CV_32FC3 image, NaN or infinite amounts (image untouched
///         only for the type errors), or an empty separation
[[nodiscard]] Result<SeparationApplied> apply_separation(const Separation& separation, cv::Mat cmy);

}  // namespace ae::optics
