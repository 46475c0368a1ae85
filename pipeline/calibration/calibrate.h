// SPDX-License-Identifier: GPL-2.0-or-later
// `edutainer calibrate`: photos of the calibration chart under each light -> the measured model
// per light. Each photo: find the chart's markers (which also say its paper), rectify to the
// chart's millimetres, take out the paper's unevenness, read every patch (median of its inner
// 60 %), decide the light (or take it from the caller), then fit each light from its photos.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "firmware_iface/core/result.h"
#include "pipeline/calibration/fit.h"

namespace ae::calibration {

/// Resolution the chart is read at: 4 px per mm (~100 dpi), 48 px across a patch.
inline constexpr double kReadPxPerMm = 4.0;

struct ChartPhoto {
  std::string what;                    ///< the photo's name, for messages
  std::string file;                    ///< its path as given (calibrate)
  std::string reveals;                 ///< "red", "green", "blue"
  std::string decided_by;              ///< "flag", "paper colour", "dark ramp"
  std::string paper;                   ///< the chart's paper ("a4", ...)
  std::vector<PatchReading> readings;  ///< every patch
};

/// Read one photo of the chart.
/// @param[in] rgb8   CV_8UC3 R, G, B
/// @param[in] what   names the photo in errors
/// @param[in] light  "" to decide from the photo; else "red", "green", "blue" or a light name
///                   (red-led, blue-gel, ...) whose primary is taken
/// @return the readings, or an invalid_input error naming the photo (no chart, markers missing,
///         an unknown light, a light it cannot tell)
[[nodiscard]] Result<ChartPhoto> read_chart_photo(const cv::Mat& rgb8, const std::string& what,
                                                  const std::string& light);

struct PhotoInput {
  std::filesystem::path file;
  std::string light;  ///< as read_chart_photo's `light`
};

struct Calibration {
  std::vector<ChartPhoto> photos;
  std::vector<FittedLight> lights;  ///< one per light seen, in red, green, blue order
};

/// Read every photo and fit each light seen.
[[nodiscard]] Result<Calibration> calibrate(const std::vector<PhotoInput>& photos);

/// "red" | "green" | "blue" for one of those or a light name (light_by_name's reveals); nullopt
/// for anything else (white included: the chart is calibrated under coloured lights).
[[nodiscard]] std::optional<std::string> primary_of_light(const std::string& light);

}  // namespace ae::calibration
