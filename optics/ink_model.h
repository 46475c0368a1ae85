// SPDX-License-Identifier: GPL-2.0-or-later
// How a CMY print looks under a light. Two models (see README.md):
//  - ideal block dyes: each ink absorbs its third of the spectrum completely and nothing else;
//  - measured cross-talk: the light's eight Neugebauer primaries (color.md §2, or integrated
//    from spectra) mixed with Demichel weights, optionally with a Yule–Nielsen n.
#pragma once

#include <cstdint>

#include <opencv2/core.hpp>

#include "firmware_iface/core/result.h"
#include "optics/light.h"

namespace ae::optics {

struct ModelOptions {
  /// Yule–Nielsen n for the measured model: 1 = plain Neugebauer (Murray–Davies per primary).
  double yule_nielsen_n = 1.0;
};

/// The eight Neugebauer primaries a model uses for a light: measured → light.primaries; ideal →
/// block dyes for the light's primary (red: C = CY = CM = CMY = 0, the rest 1), or for white the
/// Rec. 709 luminance of each corner's RGB.
[[nodiscard]] Primaries model_primaries(const Light& light, InkModelKind kind);

/// Relative luminance (paper = 1) of one pixel with ink amounts c, m, y in [0, 1] (clamped).
/// ideal: red → 1−c, green → 1−m, blue → 1−y, white → 0.2126(1−c) + 0.7152(1−m) + 0.0722(1−y)
/// (Rec. 709 luminance of the linear RGB (1−c, 1−m, 1−y)); measured: Neugebauer mix of light.primaries.
[[nodiscard]] double luminance(double c, double m, double y, const Light& light, InkModelKind kind,
                               const ModelOptions& options = {});

/// The sheet as a luminance image under a light.
/// @param[in] cmy    CV_32FC3, channels (C, M, Y) = ink amounts in [0, 1] (clamped), row 0 = top
/// @param[in] light  the light (its `reveals` for the ideal model, its `primaries` for measured)
/// @return CV_32FC1 relative luminance, paper = 1; error for an empty or non-CV_32FC3 input or NaN
[[nodiscard]] Result<cv::Mat> reveal(const cv::Mat& cmy, const Light& light, InkModelKind kind,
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
  Primaries primaries_;
  std::array<Primaries, 3> blocks_{};
  std::array<float, 3> tint_;
  cv::Vec3f paper_;
};

/// sRGB encoding of a linear value in [0, 1].
[[nodiscard]] double srgb_encode(double linear);

}  // namespace ae::optics
