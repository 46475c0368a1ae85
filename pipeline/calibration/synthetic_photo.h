// SPDX-License-Identifier: GPL-2.0-or-later
// A phone photo of a sheet under a light, made by the simulator, so calibrate and photocheck are
// tested without a camera (and a user can see what a photo should look like): the sheet's
// luminance under the measured model, tinted by the light, placed by a homography into the
// frame, blurred, vignetted, white balance off, sensor noise, sRGB and JPEG.
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include <opencv2/core/mat.hpp>

#include "firmware_iface/core/result.h"
#include "optics/ink_model.h"
#include "optics/light.h"

namespace ae::calibration {

struct PhotoConditions {
  cv::Size photo_size{1200, 1600};  ///< the camera's frame, px
  cv::Mat homography;               ///< sheet px -> photo px (3 x 3 CV_64F); empty: random_homography(seed)
  double blur_sigma_px = 1.0;       ///< Gaussian defocus, photo px
  double noise_sigma = 0.01;        ///< sensor noise, linear units of the paper's level
  double vignette = 0.25;           ///< fall-off of light at the frame's corners (0 = none)
  std::array<double, 3> white_balance{1.15, 1.0, 0.85};  ///< gains on linear R, G, B
  double exposure = 0.75;                                ///< the paper's linear level at the frame's centre
  int jpeg_quality = 70;                                 ///< 0 = a lossless PNG-like result is not offered: 1..100
  std::uint64_t seed = 1;                                ///< noise and the random homography
};

/// A random view of a sheet of `sheet` px in a frame of `photo` px: the sheet fills 60–85 % of the
/// frame, turned by any angle, with perspective (each corner moved by up to 8 % of the frame).
[[nodiscard]] cv::Mat random_homography(cv::Size sheet, cv::Size photo, std::uint64_t seed);

/// The photo as JPEG bytes.
/// @param[in] cmy  CV_32FC3 sheet (C, M, Y in [0, 1])
/// @param[in] light, kind, options  the model that makes its luminance (optics::reveal)
[[nodiscard]] Result<std::string> synthetic_photo(const cv::Mat& cmy, const optics::Light& light,
                                                  optics::InkModelKind kind, const optics::ModelOptions& options,
                                                  const PhotoConditions& conditions);

}  // namespace ae::calibration
