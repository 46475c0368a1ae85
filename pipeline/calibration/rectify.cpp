// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/calibration/rectify.h"

#include <fmt/format.h>

#include <algorithm>
#include <opencv2/aruco.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <set>

namespace ae::calibration {
namespace {

constexpr int kDetectMaxSide = 2000;

cv::Mat brightest_channel(const cv::Mat& rgb8) {
  std::vector<cv::Mat> planes;
  cv::split(rgb8, planes);
  cv::Mat out = cv::max(planes[0], planes[1]);
  return cv::max(out, planes[2]);
}

double median_of(std::vector<float>& values) {
  if (values.empty()) return 0;
  const auto mid = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), mid, values.end());
  return *mid;
}

}  // namespace

namespace {

// One detection pass over a grey image, corners scaled back by 1 / scale.
void detect(const cv::Mat& gray, double scale, FoundMarkers& found) {
  const cv::Ptr<cv::aruco::Dictionary> dictionary = cv::aruco::getPredefinedDictionary(cv::aruco::DICT_4X4_50);
  const cv::Ptr<cv::aruco::DetectorParameters> parameters = cv::aruco::DetectorParameters::create();
  parameters->cornerRefinementMethod = cv::aruco::CORNER_REFINE_SUBPIX;
  // Read each cell from 8 x 8 samples, a quarter of its edge left out: the defaults (4, 0.13)
  // lose a blurred, JPEG-compressed, foreshortened marker of 8–10 px per cell.
  parameters->perspectiveRemovePixelPerCell = 8;
  parameters->perspectiveRemoveIgnoredMarginPerCell = 0.25;
  std::vector<std::vector<cv::Point2f>> corners;
  std::vector<int> ids;
  cv::aruco::detectMarkers(gray, dictionary, corners, ids, parameters);
  std::set<int> seen, twice;
  for (std::size_t i = 0; i < ids.size(); ++i) {
    if (corners[i].size() != 4 || found.count(ids[i]) != 0) continue;  // an earlier pass found it already
    if (!seen.insert(ids[i]).second) twice.insert(ids[i]);
  }
  for (std::size_t i = 0; i < ids.size(); ++i) {
    if (seen.count(ids[i]) == 0 || twice.count(ids[i]) != 0) continue;
    std::array<cv::Point2f, 4> c;
    for (std::size_t k = 0; k < 4; ++k) c[k] = corners[i][k] * static_cast<float>(1 / scale);
    found[ids[i]] = c;
  }
}

}  // namespace

FoundMarkers find_markers(const cv::Mat& rgb8) {
  FoundMarkers found;
  if (rgb8.empty() || rgb8.type() != CV_8UC3) return found;
  const cv::Mat full = brightest_channel(rgb8);
  const int side = std::max(full.cols, full.rows);
  const double scale = side > kDetectMaxSide ? double(kDetectMaxSide) / side : 1.0;
  cv::Mat gray = full;
  if (scale < 1) cv::resize(full, gray, cv::Size(), scale, scale, cv::INTER_AREA);
  detect(gray, scale, found);
  // Small markers (under ~8 px a cell) are read far more reliably from an image twice the size.
  if (found.size() < 4 && side <= kDetectMaxSide) {
    cv::Mat twice;
    cv::resize(full, twice, cv::Size(), 2, 2, cv::INTER_CUBIC);
    detect(twice, 2.0, found);
  }
  return found;
}

Result<cv::Mat> sheet_homography(const FoundMarkers& found, const std::vector<print::SheetMarker>& expected,
                                 double px_per_mm, const std::string& what) {
  std::vector<cv::Point2f> from, to;
  std::vector<int> missing;
  for (const print::SheetMarker& m : expected) {
    const auto it = found.find(m.id);
    if (it == found.end()) {
      missing.push_back(m.id);
      continue;
    }
    // Pixel centres sit at +0.5: a corner at x mm is at x * px_per_mm − 0.5 in OpenCV coordinates.
    const auto at = [&](double x_mm, double y_mm) {
      return cv::Point2f(static_cast<float>(x_mm * px_per_mm - 0.5), static_cast<float>(y_mm * px_per_mm - 0.5));
    };
    const std::array<cv::Point2f, 4> sheet = {at(m.x_mm, m.y_mm), at(m.x_mm + m.size_mm, m.y_mm),
                                              at(m.x_mm + m.size_mm, m.y_mm + m.size_mm),
                                              at(m.x_mm, m.y_mm + m.size_mm)};
    for (std::size_t k = 0; k < 4; ++k) {
      from.push_back(it->second[k]);
      to.push_back(sheet[k]);
    }
  }
  if (!missing.empty()) {
    std::string ids;
    for (const int id : missing) ids += (ids.empty() ? "" : ", ") + std::to_string(id);
    return fail(ErrorKind::invalid_input,
                fmt::format("failed to find the sheet in the photo {}: found {} of its {} markers (missing {}); keep "
                            "the whole sheet in view, in focus and without glare",
                            what, expected.size() - missing.size(), expected.size(), ids));
  }
  cv::Mat h = cv::findHomography(from, to, 0);
  if (h.empty() || !cv::checkRange(h))
    return fail(ErrorKind::invalid_input,
                fmt::format("failed to rectify the photo {}: its markers give no homography", what));
  return h;
}

cv::Mat warp_to_sheet(const cv::Mat& linear, const cv::Mat& homography, cv::Size size) {
  cv::Mat out;
  cv::warpPerspective(linear, out, homography, size, cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar::all(0));
  return out;
}

cv::Mat light_level(const cv::Mat& linear, const cv::Vec3d& paper_colour) {
  const double total = paper_colour[0] + paper_colour[1] + paper_colour[2];
  const cv::Vec3d w = total > 0 ? paper_colour / total : cv::Vec3d(1.0 / 3, 1.0 / 3, 1.0 / 3);
  cv::Mat out;
  cv::transform(linear, out, cv::Matx13f(static_cast<float>(w[0]), static_cast<float>(w[1]), static_cast<float>(w[2])));
  return out;
}

cv::Vec3d masked_median(const cv::Mat& image, const cv::Mat& mask) {
  std::array<std::vector<float>, 3> values;
  for (int y = 0; y < image.rows; y += 2) {
    const auto* m = mask.ptr<std::uint8_t>(y);
    const auto* p = image.ptr<cv::Vec3f>(y);
    for (int x = 0; x < image.cols; x += 2)
      if (m[x] != 0)
        for (std::size_t ch = 0; ch < 3; ++ch) values[ch].push_back(p[x][static_cast<int>(ch)]);
  }
  return {median_of(values[0]), median_of(values[1]), median_of(values[2])};
}

Result<cv::Mat> paper_field(const cv::Mat& image, const cv::Mat& paper) {
  // Sample on a grid (every 2nd pixel is plenty for a quadratic) to keep the system small.
  std::vector<cv::Point> points;
  std::vector<float> values;
  for (int y = 0; y < image.rows; y += 2) {
    const auto* p = paper.ptr<std::uint8_t>(y);
    const auto* v = image.ptr<float>(y);
    for (int x = 0; x < image.cols; x += 2)
      if (p[x] != 0 && v[x] > 0) {
        points.emplace_back(x, y);
        values.push_back(v[x]);
      }
  }
  if (points.size() < 50)
    return fail(ErrorKind::invalid_input, "failed to find the paper's brightness: too little bare paper in view");
  const double sx = 1.0 / std::max(1, image.cols), sy = 1.0 / std::max(1, image.rows);
  const auto terms = [&](const cv::Point& p) {
    const double x = p.x * sx, y = p.y * sy;
    return cv::Vec6d(1, x, y, x * x, x * y, y * y);
  };
  std::vector<bool> use(points.size(), true);
  cv::Mat coef;
  for (int round = 0; round < 2; ++round) {
    // Normal equations, accumulated: a few hundred thousand samples, a 6 x 6 system.
    cv::Matx66d ata = cv::Matx66d::zeros();
    cv::Vec6d atb(0, 0, 0, 0, 0, 0);
    std::size_t used = 0;
    for (std::size_t i = 0; i < points.size(); ++i) {
      if (!use[i]) continue;
      const cv::Vec6d t = terms(points[i]);
      ata += t * t.t();
      atb += t * double(values[i]);
      ++used;
    }
    if (used < 6 || !cv::solve(cv::Mat(ata), cv::Mat(atb), coef, cv::DECOMP_SVD))
      return fail(ErrorKind::invalid_input, "failed to find the paper's brightness: the fit has no solution");
    // Drop what is more than 10 % off the fit (a shadow, a smudge, glare) and fit again.
    for (std::size_t i = 0; i < points.size(); ++i) {
      const double f = terms(points[i]).dot(cv::Vec6d(coef.ptr<double>()));
      use[i] = std::abs(values[i] - f) <= 0.1 * std::abs(f);
    }
  }
  cv::Mat field(image.size(), CV_32FC1);
  double lowest = 1e300;
  for (int y = 0; y < field.rows; ++y) {
    auto* f = field.ptr<float>(y);
    const double yy = y * sy;
    for (int x = 0; x < field.cols; ++x) {
      const double xx = x * sx;
      const double v = coef.at<double>(0) + coef.at<double>(1) * xx + coef.at<double>(2) * yy +
                       coef.at<double>(3) * xx * xx + coef.at<double>(4) * xx * yy + coef.at<double>(5) * yy * yy;
      f[x] = static_cast<float>(v);
      lowest = std::min(lowest, v);
    }
  }
  if (!(lowest > 0))
    return fail(ErrorKind::invalid_input,
                "failed to find the paper's brightness: the paper is dark in part of the photo");
  return field;
}

cv::Vec3d robust_median(const cv::Mat& image, const cv::Rect& rect, double fraction) {
  const int w = std::max(1, static_cast<int>(rect.width * fraction)),
            h = std::max(1, static_cast<int>(rect.height * fraction));
  const cv::Rect inner = cv::Rect(rect.x + (rect.width - w) / 2, rect.y + (rect.height - h) / 2, w, h) &
                         cv::Rect(0, 0, image.cols, image.rows);
  cv::Vec3d out(0, 0, 0);
  if (inner.area() == 0) return out;
  const int channels = image.channels();
  for (int ch = 0; ch < std::min(channels, 3); ++ch) {
    std::vector<float> values;
    values.reserve(static_cast<std::size_t>(inner.area()));
    for (int y = inner.y; y < inner.br().y; ++y) {
      const auto* row = image.ptr<float>(y);
      for (int x = inner.x; x < inner.br().x; ++x) values.push_back(row[x * channels + ch]);
    }
    out[ch] = median_of(values);
  }
  return out;
}

}  // namespace ae::calibration
