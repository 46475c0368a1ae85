// SPDX-License-Identifier: GPL-2.0-or-later
// How a CMY print looks under a light. Two models (see README.md):
//  - ideal block dyes: each ink absorbs its third of the spectrum completely and nothing else;
//  - measured cross-talk: the light's eight Neugebauer primaries (color.md §2, or integrated
//    from spectra) mixed with Demichel weights, optionally with a Yule–Nielsen n.
#pragma once

#include <array>
#include <cstdint>

#include <opencv2/core.hpp>

#include "firmware_iface/core/result.h"
#include "optics/light.h"
#include "optics/light_set.h"

namespace ae::optics {

/// Tone value increase (dot gain) at 50 % nominal coverage per ink (C, M, Y), as a fraction, for
/// FOGRA39 (ISO 12647-2 paper types 1–2): the least-squares fit of 4·t·a(1−a) to color.md §4's
/// +10.5/+11.6 % (C), +12.3/+13.9 % (M), +13.1/+14.6 % (Y) at 40/55 %.
inline constexpr std::array<double, 3> kFogra39TviAt50 = {0.113, 0.134, 0.142};

struct ModelOptions {
  /// Yule–Nielsen n for the measured model: 1 = plain Neugebauer (Murray–Davies per primary).
  double yule_nielsen_n = 1.0;
  /// Measured model: tone value increase at 50 % per ink (C, M, Y), in [0, 0.25]. The printed
  /// coverage of a file amount a is a + 4·tvi·a(1−a) (effective_coverage). 0 = the file's amounts
  /// are the printed coverages (the default, as before dot gain was modelled).
  std::array<double, 3> tvi_at_50{0.0, 0.0, 0.0};
};

/// The model of the printed sheet that print2d separates for: measured inks with FOGRA39 dot gain
/// (kFogra39TviAt50), Neugebauer n = 1.
[[nodiscard]] ModelOptions printed_sheet_model();

/// The model a print made for `lights` is separated, previewed and judged with: the calibration's
/// fit where the set has one (an ink file's Yule–Nielsen n and dot gain; one model serves the three
/// lights, so each value is the mean over the lights that give it), else printed_sheet_model().
[[nodiscard]] ModelOptions sheet_model(const LightSet& lights);

/// Checks a model's numbers: n finite in [1, 10], each tvi finite in [0, 0.25] (above 0.25 the
/// curve is not monotone). Errors name the value.
[[nodiscard]] Status check_model_options(const ModelOptions& options);

/// The printed coverage of a file amount a in [0, 1] (clamped): a + 4·tvi·a(1−a), exact at 0 and 1.
[[nodiscard]] inline double effective_coverage(double a, double tvi) {
  const double x = a < 0.0 ? 0.0 : (a > 1.0 ? 1.0 : a);
  return x + 4.0 * tvi * x * (1.0 - x);
}

/// The eight Neugebauer primaries a model uses for a light: measured → light.primaries; ideal →
/// block dyes for the light's primary (red: C = CY = CM = CMY = 0, the rest 1), or for white the
/// Rec. 709 luminance of each corner's RGB.
[[nodiscard]] Primaries model_primaries(const Light& light, InkModelKind kind);

/// Relative luminance (paper = 1) of one pixel with ink amounts c, m, y in [0, 1] (clamped).
/// ideal: red → 1−c, green → 1−m, blue → 1−y, white → 0.2126(1−c) + 0.7152(1−m) + 0.0722(1−y)
/// (Rec. 709 luminance of the linear RGB (1−c, 1−m, 1−y)); measured: Neugebauer mix of light.primaries
/// at the printed coverages (options.tvi_at_50 applied; the ideal model ignores options).
[[nodiscard]] double luminance(double c, double m, double y, const Light& light, InkModelKind kind,
                               const ModelOptions& options = {});

/// The sheet as a luminance image under a light.
/// @param[in] cmy    CV_32FC3, channels (C, M, Y) = ink amounts in [0, 1] (clamped), row 0 = top
/// @param[in] light  the light (its `reveals` for the ideal model, its `primaries` for measured)
/// @return CV_32FC1 relative luminance, paper = 1; error for an empty or non-CV_32FC3 input or NaN
[[nodiscard]] Result<cv::Mat> reveal(const cv::Mat& cmy, const Light& light, InkModelKind kind,
                                     const ModelOptions& options = {});

/// reveal() for a print known to hold finite ink amounts (optics::prepare_print has checked it):
/// the same image, without a second pass over the page for NaN.
[[nodiscard]] Result<cv::Mat> reveal_finite(const cv::Mat& cmy, const Light& light, InkModelKind kind,
                                            const ModelOptions& options = {});

/// How the sheet looks to the eye under the light, for preview-<light>.png.
/// A coloured light gives its tint × luminance (a red light is black to red); white light gives
/// the colours of the print: ideal (1−C, 1−M, 1−Y), measured the luminance under the ideal red,
/// green and blue block lights' measured primaries, per channel.
/// @return CV_32FC3 in R, G, B order, sRGB-encoded (IEC 61966-2-1) in [0, 1]: × 255 for an 8-bit PNG
[[nodiscard]] Result<cv::Mat> preview_rgb(const cv::Mat& cmy, const Light& light, InkModelKind kind,
                                          const ModelOptions& options = {});

/// preview_rgb one row at a time, for writers that stream a page (no page-sized float copy).
/// Does not check its input: the caller has (NaN ink gives an unspecified colour).
class PreviewPainter {
 public:
  PreviewPainter(const Light& light, InkModelKind kind, const ModelOptions& options = {});
  /// `count` pixels of C, M, Y ink amounts to sRGB-encoded R, G, B in [0, 1], as preview_rgb.
  void paint_row(const cv::Vec3f* cmy, int count, cv::Vec3f* rgb) const;
  /// The same as 8-bit R, G, B (value × 255, rounded): 3 × count bytes.
  void paint_row(const cv::Vec3f* cmy, int count, std::uint8_t* rgb8) const;

 private:
  [[nodiscard]] cv::Vec3f pixel(double c, double m, double y) const;
  bool white_, ideal_;
  double n_;
  std::array<double, 3> tvi_{};
  Primaries primaries_;
  std::array<Primaries, 3> blocks_{};
  std::array<float, 3> tint_;
  cv::Vec3f paper_;
};

/// sRGB encoding of a linear value in [0, 1].
[[nodiscard]] double srgb_encode(double linear);

}  // namespace ae::optics
