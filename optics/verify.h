// SPDX-License-Identifier: GPL-2.0-or-later
// Does a print reveal each anatomy layer under its light, and how much do the other layers
// still show? Pure functions over images; the rules are spelled out in README.md.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include "firmware_iface/core/result.h"
#include "optics/ink.h"
#include "optics/ink_model.h"
#include "optics/light.h"

namespace ae::optics {

/// One anatomy layer as printed: its ink and where it is (CV_8UC1, non-zero = inside, print size;
/// leave fold lines and labels out of it).
struct LayerSpec {
  std::string name;
  Ink ink = Ink::cyan;
  cv::Mat mask;
  cv::Mat coverage{};  ///< optional CV_8UC1 coverage 0–255 of the layer (its brightened ink amount), print size; empty:
                       ///< unknown
};

struct Thresholds {
  double min_iou = 0.9;    ///< a layer counts as revealed at this IoU (±1 px) or better
  double max_leak = 0.15;  ///< largest allowed ghost contrast of another layer
};

struct VerifyOptions {
  ModelOptions model;  ///< ink model options (Yule–Nielsen n)
  /// SSIM is computed on copies area-downscaled so the longer side is at most this many pixels
  /// (0 = full size). SSIM is reported, not judged: at 512 its 11-pixel window spans about 6 mm of
  /// an A4 page, and OpenCV's SSIM (in doubles, a dozen temporaries) needs ~20 MB instead of the
  /// ~80 MB at 1024 that made a print run measurably slower. IoU, Dice and leaks, which decide
  /// the verdict, always use full resolution.
  int ssim_max_side = 512;
  /// Keep each light's revealed image in Verdict::revealed (a print run that only needs the
  /// figures turns this off: three light sets' images would stay alive until the end).
  bool keep_revealed = true;
};

/// Figures for one layer under one of the lights meant to reveal it (mixed inks have two rows).
/// Every luminance is relative to paper under that light (paper = 1); README.md, "Verification".
struct LayerFigures {
  std::string layer;               ///< layer name
  std::string light;               ///< light name of this row
  std::string ink;                 ///< ink name ("cyan", "blue", ...)
  std::string rule;                ///< how the layer's region is found, e.g. "dark under red-led and green-led"
  double coverage = 0;             ///< typical (median) amount, inside the mask, of the ink this light reveals
  double ink_luminance = 1;        ///< model luminance of the layer's pure inks at that coverage (for reference)
  double background = 1;           ///< median L of the figure area outside every layer's ±1 px mask (1: none)
  double structure_luminance = 1;  ///< median L inside the layer's mask
  double contrast = 1;             ///< background / structure_luminance
  /// dark means L < threshold = sqrt(background × structure_luminance), midway in density between
  /// the two; 0 (nothing is dark) when the structure is not darker than its background
  double threshold = 1;
  double iou = 0, dice = 0;  ///< dark under every light of the ink vs the mask, ±1 px (decides `revealed`)
  double iou_single = 0;     ///< dark under this light alone vs the mask, ±1 px
  double dice_single = 0;
  double ssim = 0;  ///< revealed image vs the ideal one (mask at structure_luminance on background), 0–255 scale
  /// ghost of each layer not meant to show under this light, outside the layers it reveals:
  /// |1 − mean L(ghost) / background|
  std::map<std::string, double> leak_outside_by_layer;
  /// ghost of each such layer inside this layer: pixels that differ only in whether the other
  /// layer is present, at the same coverage of this one (LayerSpec::coverage; when empty, the
  /// printed amount of the ink this light reveals), |1 − mean L(present) / mean L(absent)|
  std::map<std::string, double> leak_matched_by_layer;
  std::map<std::string, double> leak_by_layer;  ///< the worse of the two per layer (what leak_ok judges)
  bool revealed = false;                        ///< iou ≥ min_iou
  bool leak_ok = true;                          ///< every leak ≤ max_leak
};

struct Verdict {
  std::string model;  ///< "ideal" or "measured"
  Thresholds thresholds;
  std::vector<LayerFigures> layers;
  bool pass = false;
  /// "bones not revealed under red-gel: IoU 0.71 < 0.90", "skin leaks under green-led: 0.31 > 0.15"
  std::vector<std::string> failures;
  /// Revealed image per light name (CV_32FC1, paper = 1), cropped to the part of the page with ink
  /// or masks (padded by 16 px; the figures are computed on that crop); not part of the JSON.
  std::map<std::string, cv::Mat> revealed;
};

/// Checks every layer under the lights its ink needs.
/// @param[in] cmy               CV_32FC3 print (C, M, Y in [0, 1])
/// @param[in] layers            unique non-empty names (at most 64), masks CV_8UC1 of the print's size,
///                              coverage empty or CV_8UC1 of the print's size
/// @param[in] light_for_primary the light playing each primary: "red" → light (reveals cyan),
///                              "green" (magenta), "blue" (yellow); only the primaries the
///                              layers need must be present, and each light's `reveals` must match its key
/// @param[in] kind              ink model
/// @param[in] thresholds        pass bars
/// A layer whose mask is empty (its structure covers nothing in the view), a page with no ink at
/// all and a figure that is not finite are failures of the verdict, never a pass.
/// @return figures and verdict, or an error for bad inputs (type, size, missing light, thresholds
///         not finite or outside [0, 1]; a coverage of the wrong type or size is invalid_input)
[[nodiscard]] Result<Verdict> verify_print(const cv::Mat& cmy, const std::vector<LayerSpec>& layers,
                                           const std::map<std::string, Light>& light_for_primary, InkModelKind kind,
                                           const Thresholds& thresholds, const VerifyOptions& options = {});

/// What a verification needs that depends on the print and its layers only, not on the lights:
/// made once by prepare_print and used for several light sets (a print run checks three).
struct PreparedPrint {
  cv::Rect box;                                 ///< the part of the page with ink or masks, padded by 16 px
  cv::Mat cmy;                                  ///< the print cropped to box (shares the caller's pixels)
  std::vector<LayerSpec> layers;                ///< masks and coverages cropped to box
  cv::Mat background;                           ///< the figure area (box of inked pixels) outside every ±1 px mask
  std::vector<cv::Mat> masks;                   ///< binary (0 / 255) masks, cropped
  std::vector<cv::Mat> wide_masks;              ///< the same dilated by ±1 px
  std::vector<std::array<double, 3>> coverage;  ///< median C, M, Y of each layer's own inks inside its mask
  /// Which layers each pixel lies in, as an index into `patterns` (bit i = inside layer i), or −1
  /// on the ±1 px edge of any layer (CV_32SC1): the matched leak compares pixels of equal pattern
  /// but for one layer.
  cv::Mat pattern_id;
  std::vector<std::uint64_t> patterns;
  bool has_ink = false;            ///< any pixel of the page carries ink
  cv::Size ssim_size;              ///< the crop's size after SSIM's downscale
  std::vector<cv::Mat> ssim_fill;  ///< each mask's area fraction (0–1) at ssim_size
  VerifyOptions options;
};

/// Check a print and its layers and make their light-independent parts.
/// @return as verify_print's errors for the print and layers (type, size, names, NaN ink)
[[nodiscard]] Result<PreparedPrint> prepare_print(const cv::Mat& cmy, const std::vector<LayerSpec>& layers,
                                                  const VerifyOptions& options = {});

/// verify_print for a prepared print (same figures).
[[nodiscard]] Result<Verdict> verify_print(const PreparedPrint& print,
                                           const std::map<std::string, Light>& light_for_primary, InkModelKind kind,
                                           const Thresholds& thresholds);

/// The primaries ("red", "green", "blue") whose lights reveal an ink: cyan → red, blue → red, green.
[[nodiscard]] std::vector<std::string> revealing_primaries(Ink ink);

/// IoU and Dice of two masks with ±1 px tolerance (see README.md): Dice = (|A ∩ dil(B)| +
/// |B ∩ dil(A)|) / (|A| + |B|) with a 3 × 3 dilation, IoU = Dice / (2 − Dice); two empty masks give 1.
struct Overlap {
  double iou = 1, dice = 1;
};
[[nodiscard]] Overlap tolerant_overlap(const cv::Mat& a, const cv::Mat& b);

/// Mean SSIM (cv::quality::QualitySSIM) of two same-size CV_32FC1 images in [0, 1], scaled to 0–255
/// first because SSIM's constants assume that scale (color.md §5); both are area-downscaled first
/// when the longer side exceeds max_side (0 = never).
[[nodiscard]] double ssim01(const cv::Mat& reference, const cv::Mat& image, int max_side = 0);

/// report.json form of a verdict (without the images), and back.
[[nodiscard]] nlohmann::json to_json(const Verdict& verdict);
[[nodiscard]] Result<Verdict> verdict_from_json(const nlohmann::json& json);

}  // namespace ae::optics
