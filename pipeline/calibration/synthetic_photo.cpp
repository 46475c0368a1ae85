// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/calibration/synthetic_photo.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "pipeline/calibration/photo.h"

namespace ae::calibration {

cv::Mat random_homography(cv::Size sheet, cv::Size photo, std::uint64_t seed) {
  cv::RNG rng(seed);
  const double angle = rng.uniform(0.0, 2 * CV_PI);
  const double fill = rng.uniform(0.6, 0.85);
  // The turned sheet's bounding box fits `fill` of the frame.
  const double ca = std::abs(std::cos(angle)), sa = std::abs(std::sin(angle));
  const double box_w = sheet.width * ca + sheet.height * sa, box_h = sheet.width * sa + sheet.height * ca;
  const double scale = fill * std::min(photo.width / box_w, photo.height / box_h);
  const cv::Point2f centre(static_cast<float>(photo.width / 2.0), static_cast<float>(photo.height / 2.0));
  const std::array<cv::Point2f, 4> from = {
      cv::Point2f(0, 0), cv::Point2f(static_cast<float>(sheet.width), 0),
      cv::Point2f(static_cast<float>(sheet.width), static_cast<float>(sheet.height)),
      cv::Point2f(0, static_cast<float>(sheet.height))};
  std::array<cv::Point2f, 4> to{};
  const double jitter = 0.08 * std::min(photo.width, photo.height) * (1 - fill) / 0.4;
  for (std::size_t i = 0; i < 4; ++i) {
    const double x = (from[i].x - sheet.width / 2.0) * scale, y = (from[i].y - sheet.height / 2.0) * scale;
    const double rx = x * std::cos(angle) - y * std::sin(angle), ry = x * std::sin(angle) + y * std::cos(angle);
    to[i] = centre + cv::Point2f(static_cast<float>(rx + rng.uniform(-jitter, jitter)),
                                 static_cast<float>(ry + rng.uniform(-jitter, jitter)));
  }
  cv::Mat h;
  cv::getPerspectiveTransform(from.data(), to.data()).convertTo(h, CV_64F);
  return h;
}

Result<std::string> synthetic_photo(const cv::Mat& cmy, const optics::Light& light, optics::InkModelKind kind,
                                    const optics::ModelOptions& options, const PhotoConditions& conditions) {
  auto luminance = optics::reveal(cmy, light, kind, options);
  if (!luminance) return luminance.error().context("failed to make a synthetic photo");
  const cv::Mat h = conditions.homography.empty()
                        ? random_homography(cmy.size(), conditions.photo_size, conditions.seed)
                        : conditions.homography;
  // The table under the sheet: dark, lit by the same light.
  cv::Mat frame;
  cv::warpPerspective(*luminance, frame, h, conditions.photo_size, cv::INTER_LINEAR, cv::BORDER_CONSTANT,
                      cv::Scalar(0.05));
  if (conditions.blur_sigma_px > 0) cv::GaussianBlur(frame, frame, cv::Size(), conditions.blur_sigma_px);
  cv::RNG rng(conditions.seed ^ 0x9e3779b97f4a7c15ULL);
  const double cx = frame.cols / 2.0, cy = frame.rows / 2.0, r2max = cx * cx + cy * cy;
  cv::Mat rgb8(frame.size(), CV_8UC3);
  for (int y = 0; y < frame.rows; ++y) {
    const auto* l = frame.ptr<float>(y);
    auto* out = rgb8.ptr<cv::Vec3b>(y);
    for (int x = 0; x < frame.cols; ++x) {
      const double r2 = ((x - cx) * (x - cx) + (y - cy) * (y - cy)) / r2max;
      const double level = conditions.exposure * (1 - conditions.vignette * r2) * l[x];
      for (int ch = 0; ch < 3; ++ch) {
        const double noise = rng.gaussian(conditions.noise_sigma) * conditions.exposure;
        const double linear = std::clamp(
            level * light.tint[static_cast<std::size_t>(ch)] * conditions.white_balance[static_cast<std::size_t>(ch)] +
                noise,
            0.0, 1.0);
        out[x][ch] = cv::saturate_cast<std::uint8_t>(optics::srgb_encode(linear) * 255.0);
      }
    }
  }
  return encode_jpeg(rgb8, conditions.jpeg_quality);
}

}  // namespace ae::calibration
