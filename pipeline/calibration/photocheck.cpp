// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/calibration/photocheck.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "common/files/read_file.h"
#include "optics/ink.h"
#include "pipeline/calibration/calibrate.h"
#include "pipeline/calibration/photo.h"
#include "pipeline/calibration/rectify.h"
#include "pipeline/print/markers.h"
#include "pipeline/print/read_png.h"

namespace ae::calibration {
namespace {

namespace fs = std::filesystem;
constexpr std::uintmax_t kMaxReportBytes = 64U << 20;

struct PrintedLayer {
  std::string name;
  optics::Ink ink;
  cv::Mat mask;  // judged size, 0 / 255
};

struct PrintFolder {
  int width_px = 0, height_px = 0, dpi = 0;
  cv::Rect image_area_px;
  std::vector<print::SheetMarker> markers;
  std::vector<PrintedLayer> layers;
};

Error bad_folder(const fs::path& dir, const std::string& why) {
  return fail(ErrorKind::invalid_input, fmt::format("failed to read the print folder {}: {}", dir.string(), why));
}

Result<PrintFolder> read_print_folder(const fs::path& dir) {
  auto text = files::read_file(dir / "report.json", kMaxReportBytes);
  if (!text) return text.error().context("failed to read the print folder " + dir.string());
  const nlohmann::json report = nlohmann::json::parse(*text, nullptr, false);
  if (report.is_discarded() || !report.is_object()) return bad_folder(dir, "report.json is not a JSON object");
  PrintFolder folder;
  const nlohmann::json& page = report.value("page", nlohmann::json::object());
  const auto integer = [&](const char* key, int& out) {
    if (!page.contains(key) || !page[key].is_number_integer()) return false;
    out = page[key].get<int>();
    return out > 0 && out <= 100000;
  };
  if (!integer("width_px", folder.width_px) || !integer("height_px", folder.height_px) || !integer("dpi", folder.dpi))
    return bad_folder(dir, "report.json has no page size and dpi");
  const nlohmann::json area = page.value("image_area_px", nlohmann::json::array());
  if (!area.is_array() || area.size() != 4 ||
      !std::all_of(area.begin(), area.end(), [](const auto& v) { return v.is_number_integer(); }))
    return bad_folder(dir, "report.json has no image area");
  folder.image_area_px = cv::Rect(area[0].get<int>(), area[1].get<int>(), area[2].get<int>(), area[3].get<int>()) &
                         cv::Rect(0, 0, folder.width_px, folder.height_px);
  if (!report.contains("markers"))
    return bad_folder(dir, "the print has no markers (make it again with `edutainer print2d --markers`)");
  auto markers = print::markers_from_json(report["markers"]);
  if (!markers) return markers.error().context("failed to read " + (dir / "report.json").string());
  folder.markers = std::move(markers).value();
  if (folder.markers.size() != 4) return bad_folder(dir, "report.json lists other than four markers");
  if (!report.contains("layers") || !report["layers"].is_array() || report["layers"].empty())
    return bad_folder(dir, "report.json lists no layers");
  for (const nlohmann::json& entry : report["layers"]) {
    if (!entry.is_object() || !entry.contains("name") || !entry["name"].is_string() || !entry.contains("ink") ||
        !entry["ink"].is_string())
      return bad_folder(dir, "a layer without a name and an ink");
    const std::string name = entry["name"].get<std::string>();
    const auto ink = optics::parse_ink(entry["ink"].get<std::string>());
    if (!ink) return bad_folder(dir, fmt::format("layer \"{}\" has an unknown ink", name));
    if (name.empty()) return bad_folder(dir, "a layer without a name");
    // report.json names each layer's mask (print2d: "mask-NAME.png"); only a plain name in the folder is read.
    if (!entry.contains("mask") || !entry["mask"].is_string())
      return bad_folder(dir, fmt::format("layer \"{}\" names no mask file", name));
    const std::string mask_name = entry["mask"].get<std::string>();
    if (mask_name.empty() || mask_name.find('/') != std::string::npos || mask_name.front() == '.')
      return bad_folder(dir, fmt::format("layer \"{}\" names its mask \"{}\", not a plain file name", name, mask_name));
    const fs::path file = dir / mask_name;
    std::error_code ec;
    if (!fs::exists(file, ec))
      return fail(ErrorKind::not_found, fmt::format("failed to read the print folder {}: layer \"{}\" has no mask {}",
                                                    dir.string(), name, file.string()));
    auto mask = print::read_png(file, print::PngPixels::gray);
    if (!mask)
      return fail(ErrorKind::invalid_input,
                  mask.error().context(fmt::format("failed to read the mask of layer \"{}\"", name)).message());
    if (mask->cols != folder.width_px || mask->rows != folder.height_px)
      return bad_folder(dir, fmt::format("the mask of layer \"{}\" is {} x {} px, the page {} x {}", name, mask->cols,
                                         mask->rows, folder.width_px, folder.height_px));
    folder.layers.push_back({name, *ink, *mask});
  }
  return folder;
}

double mean_where(const cv::Mat& image, const cv::Mat& mask) {
  return cv::countNonZero(mask) > 0 ? cv::mean(image, mask)[0] : std::nan("");
}

double median_where(const cv::Mat& image, const cv::Mat& mask) {
  std::vector<float> values;
  for (int y = 0; y < image.rows; ++y) {
    const auto* m = mask.ptr<std::uint8_t>(y);
    const auto* v = image.ptr<float>(y);
    for (int x = 0; x < image.cols; ++x)
      if (m[x] != 0) values.push_back(v[x]);
  }
  if (values.empty()) return std::nan("");
  const auto mid = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), mid, values.end());
  return *mid;
}

cv::Mat dilate1(const cv::Mat& mask) {
  cv::Mat out;
  cv::dilate(mask, out, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(3, 3)));
  return out;
}

}  // namespace

Result<PhotoCheck> photocheck(const fs::path& print_dir, const cv::Mat& rgb8, const std::string& what,
                              const std::string& light, const optics::Thresholds& thresholds) {
  const auto primary = primary_of_light(light);
  if (!primary)
    return fail(ErrorKind::invalid_input, fmt::format("failed to check the photo {}: unknown light \"{}\" (red, green, "
                                                      "blue or a coloured light's name)",
                                                      what, light));
  auto folder = read_print_folder(print_dir);
  if (!folder) return folder.error();
  std::vector<std::size_t> revealed, others;
  for (std::size_t i = 0; i < folder->layers.size(); ++i) {
    const auto p = optics::revealing_primaries(folder->layers[i].ink);
    (std::find(p.begin(), p.end(), *primary) != p.end() ? revealed : others).push_back(i);
  }
  if (revealed.empty())
    return fail(ErrorKind::invalid_input,
                fmt::format("failed to check the photo {}: no layer of {} is meant to show under "
                            "{} light",
                            what, print_dir.string(), *primary));

  // Judge at up to kCheckMaxSide px: the photo's homography onto that raster, masks area-reduced.
  const double scale = std::min(1.0, double(kCheckMaxSide) / std::max(folder->width_px, folder->height_px));
  const cv::Size size(std::max(1, static_cast<int>(std::lround(folder->width_px * scale))),
                      std::max(1, static_cast<int>(std::lround(folder->height_px * scale))));
  const double px_per_mm = folder->dpi / 25.4 * scale;
  const FoundMarkers found = find_markers(rgb8);
  auto homography = sheet_homography(found, folder->markers, px_per_mm, what);
  if (!homography) return homography.error();
  const cv::Mat sheet = warp_to_sheet(srgb_to_linear(rgb8), *homography, size);

  const auto to_size = [&](const cv::Rect& r) {
    return cv::Rect(static_cast<int>(std::lround(r.x * scale)), static_cast<int>(std::lround(r.y * scale)),
                    static_cast<int>(std::lround(r.width * scale)), static_cast<int>(std::lround(r.height * scale))) &
           cv::Rect(0, 0, size.width, size.height);
  };
  const cv::Rect area = to_size(folder->image_area_px);
  // Bare paper: the margins (the image area may hold a tinted background), 1 mm inside the
  // sheet's edge, clear of the markers by 2 mm.
  cv::Mat paper(size, CV_8UC1, cv::Scalar(0));
  const int edge = std::max(1, static_cast<int>(std::lround(px_per_mm)));
  paper(cv::Rect(edge, edge, std::max(1, size.width - 2 * edge), std::max(1, size.height - 2 * edge))).setTo(255);
  paper(area).setTo(0);
  for (const print::SheetMarker& m : folder->markers) {
    const double pad = 2 + m.size_mm / print::kMarkerCells;
    cv::rectangle(
        paper,
        cv::Rect(cv::Point(static_cast<int>((m.x_mm - pad) * px_per_mm), static_cast<int>((m.y_mm - pad) * px_per_mm)),
                 cv::Point(static_cast<int>((m.x_mm + m.size_mm + pad) * px_per_mm),
                           static_cast<int>((m.y_mm + m.size_mm + pad) * px_per_mm))),
        cv::Scalar(0), cv::FILLED);
  }
  const cv::Mat level = light_level(sheet, masked_median(sheet, paper));
  auto field = paper_field(level, paper);
  if (!field) return field.error().context("failed to check the photo " + what);

  PhotoCheck check;
  check.light = *primary;
  cv::divide(level, *field, check.relative);
  std::vector<cv::Mat> masks, wide;
  for (const PrintedLayer& layer : folder->layers) {
    cv::Mat small;
    cv::resize(layer.mask, small, size, 0, 0, cv::INTER_AREA);
    cv::threshold(small, small, 127, 255, cv::THRESH_BINARY);
    masks.push_back(small);
    wide.push_back(dilate1(small));
  }
  cv::Mat in_area(size, CV_8UC1, cv::Scalar(0));
  in_area(area).setTo(255);
  cv::Mat any_layer(size, CV_8UC1, cv::Scalar(0)), any_revealed(size, CV_8UC1, cv::Scalar(0));
  for (std::size_t i = 0; i < wide.size(); ++i) any_layer |= wide[i];
  for (const std::size_t i : revealed) any_revealed |= wide[i];
  const cv::Mat background_mask = in_area & ~any_layer;
  check.background = median_where(check.relative, background_mask);
  const double background_mean =
      cv::countNonZero(background_mask) > 0 ? mean_where(check.relative, background_mask) : 1.0;

  for (const std::size_t i : revealed) {
    PhotoLayerFigures f;
    f.layer = folder->layers[i].name;
    f.ink_level = median_where(check.relative, masks[i]);
    f.threshold = ((std::isfinite(check.background) ? check.background : 1.0) + f.ink_level) / 2;
    cv::Mat dark = (check.relative < f.threshold) & in_area;
    cv::Mat mask = masks[i].clone();
    // Other layers this light is meant to darken are dark by design: left out, except where they overlap this one.
    for (const std::size_t j : revealed) {
      if (j == i) continue;
      const cv::Mat dont_care = wide[j] & ~masks[i];
      dark.setTo(0, dont_care);
      mask.setTo(0, dont_care);
    }
    const optics::Overlap o = optics::tolerant_overlap(dark, mask);
    f.iou = o.iou;
    f.dice = o.dice;
    f.revealed = cv::countNonZero(masks[i]) > 0 && std::isfinite(f.iou) && f.iou >= thresholds.min_iou;
    if (cv::countNonZero(masks[i]) == 0)
      check.failures.push_back(fmt::format("{} covers nothing in the view: its mask is empty", f.layer));
    else if (!f.revealed)
      check.failures.push_back(fmt::format("{} not revealed under {} light in the photo: IoU {:.2f} < {:.2f}", f.layer,
                                           *primary, f.iou, thresholds.min_iou));
    check.layers.push_back(f);
  }
  for (const std::size_t i : others) {
    const cv::Mat inside = masks[i] & ~any_revealed;
    const double ghost = cv::countNonZero(inside) == 0
                             ? 0.0
                             : std::clamp(1 - mean_where(check.relative, inside) / background_mean, 0.0, 1.0);
    check.leak_by_layer[folder->layers[i].name] = ghost;
    if (!(ghost <= thresholds.max_leak))
      check.failures.push_back(fmt::format("{} leaks under {} light in the photo: {:.2f} > {:.2f}",
                                           folder->layers[i].name, *primary, ghost, thresholds.max_leak));
  }
  check.pass = check.failures.empty();
  return check;
}

}  // namespace ae::calibration
