// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/calibration/calibrate.h"

#include <fmt/format.h>

#include <cmath>
#include <map>
#include <opencv2/imgproc.hpp>

#include "optics/light.h"
#include "pipeline/calibration/chart.h"
#include "pipeline/calibration/photo.h"
#include "pipeline/calibration/rectify.h"

namespace ae::calibration {
namespace {

constexpr double kWindow = 0.6;  // inner fraction of a patch that is read

cv::Rect mm_rect(double x_mm, double y_mm, double w_mm, double h_mm) {
  const auto px = [](double mm) { return static_cast<int>(std::lround(mm * kReadPxPerMm)); };
  return {px(x_mm), px(y_mm), px(x_mm + w_mm) - px(x_mm), px(y_mm + h_mm) - px(y_mm)};
}

// Bare paper of the chart at kReadPxPerMm: inside the area between the margins, 2 mm clear of
// every patch and 3 mm of every marker.
cv::Mat chart_paper_mask(const Chart& chart, cv::Size size) {
  cv::Mat mask(size, CV_8UC1, cv::Scalar(0));
  const double m = chart.spec.margin_mm;
  const double w = chart.layout.width_mm - 2 * m, h = chart.layout.height_mm - 2 * m - chart.spec.legend_height_mm;
  mask(mm_rect(m + 1, m + 1, w - 2, h - 2) & cv::Rect(0, 0, size.width, size.height)).setTo(255);
  for (const Patch& p : chart.patches)
    cv::rectangle(mask, mm_rect(p.x_mm - 2, p.y_mm - 2, kPatchMm + 4, kPatchMm + 4), cv::Scalar(0), cv::FILLED);
  for (const print::SheetMarker& mk : chart.markers)
    cv::rectangle(mask, mm_rect(mk.x_mm - 3, mk.y_mm - 3, mk.size_mm + 6, mk.size_mm + 6), cv::Scalar(0), cv::FILLED);
  return mask;
}

// The chart whose markers the photo shows: the first id of a group of four that was seen.
Result<Chart> chart_in_photo(const FoundMarkers& found, const std::string& what) {
  for (const auto size : {print::PaperSize::a4, print::PaperSize::a3, print::PaperSize::letter}) {
    const int first = chart_first_marker_id(size);
    for (int id = first; id < first + 4; ++id)
      if (found.count(id) != 0) return make_chart(size, 72);  // dpi only matters for rendering
  }
  if (found.empty())
    return fail(ErrorKind::invalid_input,
                fmt::format("failed to read the photo {}: no calibration chart markers in it (print the chart with "
                            "`edutainer chart` and keep all four corner markers in view)",
                            what));
  return fail(ErrorKind::invalid_input,
              fmt::format("failed to read the photo {}: its markers are not a calibration chart's (a print made with "
                          "--markers? use `edutainer photocheck` for those)",
                          what));
}

}  // namespace

std::optional<std::string> primary_of_light(const std::string& light) {
  if (light == "red" || light == "green" || light == "blue") return light;
  auto named = optics::light_by_name(light);
  if (!named || named->reveals == "white") return std::nullopt;
  return named->reveals;
}

Result<ChartPhoto> read_chart_photo(const cv::Mat& rgb8, const std::string& what, const std::string& light) {
  std::optional<std::string> given;
  if (!light.empty()) {
    given = primary_of_light(light);
    if (!given)
      return fail(ErrorKind::invalid_input,
                  fmt::format("failed to read the photo {}: unknown light \"{}\" (red, green, "
                              "blue or a coloured light's name)",
                              what, light));
  }
  const FoundMarkers found = find_markers(rgb8);
  auto chart = chart_in_photo(found, what);
  if (!chart) return chart.error();
  auto homography = sheet_homography(found, chart->markers, kReadPxPerMm, what);
  if (!homography) return homography.error();
  const cv::Size size(static_cast<int>(std::lround(chart->layout.width_mm * kReadPxPerMm)),
                      static_cast<int>(std::lround(chart->layout.height_mm * kReadPxPerMm)));
  const cv::Mat sheet = warp_to_sheet(srgb_to_linear(rgb8), *homography, size);
  const cv::Mat paper_mask = chart_paper_mask(*chart, size);
  const cv::Vec3d paper_rgb = masked_median(sheet, paper_mask);
  const cv::Mat sum = light_level(sheet, paper_rgb);
  auto field = paper_field(sum, paper_mask);
  if (!field) return field.error().context("failed to read the photo " + what);
  cv::Mat relative;
  cv::divide(sum, *field, relative);

  ChartPhoto photo;
  photo.what = what;
  photo.paper = std::string(print::paper_size_name(chart->spec.size));
  for (const Patch& p : chart->patches) {
    const cv::Rect r = mm_rect(p.x_mm, p.y_mm, kPatchMm, kPatchMm);
    photo.readings.push_back({p.name, p.c, p.m, p.y, robust_median(relative, r, kWindow)[0]});
  }
  if (given) {
    photo.reveals = *given;
    photo.decided_by = "flag";
  } else {
    auto guessed = guess_light(paper_rgb, photo.readings, photo.decided_by);
    if (!guessed)
      return fail(
          ErrorKind::invalid_input,
          fmt::format("failed to tell which light the photo {} was taken under (no ramp goes dark and the paper "
                      "is not clearly red, green or blue); say it with --light red={}",
                      what, what));
    photo.reveals = *guessed;
  }
  return photo;
}

Result<Calibration> calibrate(const std::vector<PhotoInput>& photos) {
  if (photos.empty()) return fail(ErrorKind::invalid_input, "failed to calibrate: no photos given");
  Calibration out;
  std::map<std::string, std::vector<const ChartPhoto*>> by_light;
  out.photos.reserve(photos.size());
  for (const PhotoInput& input : photos) {
    const std::string what = "\"" + input.file.string() + "\"";
    auto rgb = read_photo(input.file);
    if (!rgb) return rgb.error().context("failed to calibrate");
    auto photo = read_chart_photo(*rgb, what, input.light);
    if (!photo) return photo.error().context("failed to calibrate");
    photo->file = input.file.string();
    if (!out.photos.empty() && out.photos.front().paper != photo->paper)
      return fail(ErrorKind::invalid_input,
                  fmt::format("failed to calibrate: {} shows the {} chart but {} the {} one", what, photo->paper,
                              out.photos.front().what, out.photos.front().paper));
    out.photos.push_back(std::move(photo).value());
  }
  for (const ChartPhoto& p : out.photos) by_light[p.reveals].push_back(&p);
  for (const std::string primary : {"red", "green", "blue"}) {
    const auto it = by_light.find(primary);
    if (it == by_light.end()) continue;
    std::vector<PatchReading> readings;
    std::vector<std::string> names;
    for (const ChartPhoto* p : it->second) {
      readings.insert(readings.end(), p->readings.begin(), p->readings.end());
      names.push_back(p->file);
    }
    auto fit = fit_light(readings, primary);
    if (!fit) return fit.error().context("failed to calibrate");
    fit->photos = names;
    out.lights.push_back(std::move(fit).value());
  }
  return out;
}

}  // namespace ae::calibration
