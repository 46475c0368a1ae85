// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/app/verify_dir.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdint>
#include <opencv2/imgproc.hpp>
#include <set>
#include <string>
#include <vector>

#include "common/files/read_file.h"
#include "optics/light.h"
#include "pipeline/app/light_sets.h"
#include "pipeline/app/print_outputs.h"
#include "pipeline/app/verification.h"
#include "pipeline/app/verify_net_dir.h"
#include "pipeline/print/markers.h"
#include "pipeline/print/read_cmyk_pdf.h"
#include "pipeline/print/read_png.h"
#include "pipeline/render/composite.h"

namespace ae::app {
namespace {

namespace fs = std::filesystem;

// A preview may differ from the page painted again by this many 8-bit levels: print.png holds the
// page's ink amounts rounded to 1/255, the preview was painted from the unrounded ones.
constexpr int kPreviewTolerance = 6;
// print.pdf and print.png round the same ink amounts to 8 bits, each its own way.
constexpr int kPdfTolerance = 1;
constexpr std::uintmax_t kMaxReportBytes = 64U << 20;

// `name` inside `dir`: a plain file name whose file (after symlinks) is a regular file in `dir`.
Result<fs::path> inside(const fs::path& dir, const std::string& name) {
  const auto bad = [&](const std::string& why) {
    return fail(ErrorKind::invalid_input, fmt::format("failed to read \"{}\" of {}: {}", name, dir.string(), why));
  };
  if (name.empty() || name == "." || name == ".." || name.find('/') != std::string::npos ||
      name.find('\0') != std::string::npos)
    return bad("only plain file names inside the print folder are read");
  const fs::path file = dir / name;
  std::error_code ec;
  const auto status = fs::symlink_status(file, ec);
  if (ec || !fs::exists(status))
    return fail(ErrorKind::not_found, fmt::format("failed to read \"{}\": no such file", file.string()));
  if (fs::is_symlink(status)) {
    const fs::path target = fs::canonical(file, ec);
    if (ec) return bad("a symlink that does not resolve (" + ec.message() + ")");
    const fs::path folder = fs::canonical(dir, ec);
    if (ec || target.parent_path() != folder) return bad("a symlink out of the print folder");
  }
  if (!fs::is_regular_file(file, ec)) return bad("not a regular file");
  return file;
}

Result<nlohmann::json> read_report(const fs::path& dir) {
  auto file = inside(dir, "report.json");
  if (!file) return fail(file.error().kind(), file.error().context("not a print folder").message());
  auto text = files::read_file(*file, kMaxReportBytes);
  if (!text) return text.error();
  nlohmann::json report = nlohmann::json::parse(*text, nullptr, /*allow_exceptions=*/false);
  if (report.is_discarded())
    return fail(ErrorKind::invalid_input, fmt::format("failed to read \"{}\": not valid JSON", file->string()));
  if (!report.is_object() || !report.contains("layers") || !report["layers"].is_array())
    return fail(ErrorKind::invalid_input, fmt::format("failed to read \"{}\": no \"layers\" list", file->string()));
  return report;
}

struct Layer {
  std::string name;
  optics::Ink ink;
};

// The layers of the report: names and inks only.
Result<std::vector<Layer>> report_layers(const nlohmann::json& report, const fs::path& dir) {
  std::vector<Layer> layers;
  std::set<std::string> names;
  for (const auto& entry : report["layers"]) {
    const std::string where = (dir / "report.json").string();
    if (!entry.is_object() || !entry.contains("name") || !entry["name"].is_string() || !entry.contains("ink") ||
        !entry["ink"].is_string())
      return fail(ErrorKind::invalid_input, fmt::format("failed to read \"{}\": a layer without a name and an ink", where));
    const std::string name = entry["name"].get<std::string>();
    const auto ink = optics::parse_ink(entry["ink"].get<std::string>());
    if (name.empty() || !ink)
      return fail(ErrorKind::invalid_input, fmt::format("failed to read \"{}\": a layer without a valid name and ink", where));
    if (!names.insert(name).second)
      return fail(ErrorKind::invalid_input, fmt::format("failed to read \"{}\": layer \"{}\" given twice", where, name));
    // The mask is always mask-NAME.png: a "mask" entry may only repeat that.
    if (entry.contains("mask") && entry["mask"] != mask_file(name))
      return fail(ErrorKind::invalid_input, fmt::format("failed to read \"{}\": layer \"{}\" names its mask {}; "
                                                        "verify reads only \"{}\"", where, name, entry["mask"].dump(),
                                                        mask_file(name)));
    layers.push_back({name, *ink});
  }
  return layers;
}

// How far two same-size 8-bit images differ: pixels beyond `tolerance`, and the largest difference.
struct Difference {
  std::size_t pixels = 0;
  int largest = 0;
};

Difference difference(const cv::Mat& a, const cv::Mat& b, int tolerance) {
  cv::Mat diff;
  cv::absdiff(a, b, diff);
  cv::Mat per_pixel = diff.reshape(1, static_cast<int>(diff.total()));
  cv::reduce(per_pixel, per_pixel, 1, cv::REDUCE_MAX);
  double largest = 0;
  cv::minMaxLoc(per_pixel, nullptr, &largest);
  return {static_cast<std::size_t>(cv::countNonZero(per_pixel > tolerance)), static_cast<int>(largest)};
}

std::string differs(const std::string& what, const Difference& d, std::size_t total) {
  return fmt::format("{}: {} of {} pixels differ (by up to {} of 255)", what, d.pixels, total, d.largest);
}

// print.pdf's image against print.png: C, M, Y = 255 − R, G, B, and K = 0.
std::vector<std::string> check_pdf(const fs::path& dir, const cv::Mat& rgb8) {
  auto file = inside(dir, "print.pdf");
  if (!file) return {"print.pdf: " + file.error().message()};
  auto cmyk = print::read_cmyk_pdf_image(*file);
  if (!cmyk) return {"print.pdf is not the print: " + cmyk.error().message()};
  if (cmyk->size() != rgb8.size())
    return {fmt::format("print.pdf's image is {} x {} px but print.png is {} x {}", cmyk->cols, cmyk->rows, rgb8.cols,
                        rgb8.rows)};
  std::vector<cv::Mat> planes;
  cv::split(*cmyk, planes);
  std::vector<std::string> problems;
  if (cv::countNonZero(planes[3]) > 0)
    problems.push_back(fmt::format("print.pdf has black (K) ink in {} pixels; the print uses C, M and Y only",
                                   cv::countNonZero(planes[3])));
  cv::Mat cmy8;
  planes.pop_back();
  cv::merge(planes, cmy8);
  const cv::Mat expected = cv::Scalar::all(255) - rgb8;
  if (const Difference d = difference(cmy8, expected, kPdfTolerance); d.pixels > 0)
    problems.push_back(differs("print.pdf does not match print.png", d, rgb8.total()));
  return problems;
}

// Each preview against the page painted again under its light.
std::vector<std::string> check_previews(const fs::path& dir, const cv::Mat& cmy) {
  std::vector<std::string> problems;
  for (const PreviewOutput& preview : preview_outputs()) {
    auto file = inside(dir, preview.file);
    if (!file) {
      problems.push_back(preview.file + ": " + file.error().message());
      continue;
    }
    auto image = print::read_png(*file, print::PngPixels::rgb);
    if (!image) {
      problems.push_back(preview.file + " is not a preview: " + image.error().message());
      continue;
    }
    if (image->size() != cmy.size()) {
      problems.push_back(fmt::format("{} is {} x {} px but print.png is {} x {}", preview.file, image->cols, image->rows,
                                     cmy.cols, cmy.rows));
      continue;
    }
    auto light = optics::light_by_name(preview.light);
    if (!light) {
      problems.push_back(light.error().message());
      continue;
    }
    const optics::PreviewPainter painter(*light, optics::InkModelKind::measured);
    cv::Mat expected(cmy.size(), CV_8UC3);
    cv::parallel_for_(cv::Range(0, cmy.rows), [&](const cv::Range& rows) {
      for (int y = rows.start; y < rows.end; ++y) painter.paint_row(cmy.ptr<cv::Vec3f>(y), cmy.cols, expected.ptr<std::uint8_t>(y));
    });
    if (const Difference d = difference(*image, expected, kPreviewTolerance); d.pixels > 0)
      problems.push_back(differs(fmt::format("{} does not show the page under {}", preview.file, preview.light), d, cmy.total()));
  }
  return problems;
}

// The report's file list may name only the outputs verify checks.
std::vector<std::string> check_listed_files(const nlohmann::json& report, const std::vector<Layer>& layers) {
  std::set<std::string> known = {"print.pdf", "print.png"};
  for (const PreviewOutput& p : preview_outputs()) known.insert(p.file);
  for (const Layer& l : layers) known.insert(mask_file(l.name));
  std::vector<std::string> problems;
  if (!report.contains("files")) return problems;
  if (!report["files"].is_array()) return {"report.json's \"files\" is not a list"};
  for (const auto& f : report["files"]) {
    const std::string name = f.is_string() ? f.get<std::string>() : f.dump();
    if (known.count(name) == 0) problems.push_back(fmt::format("report.json lists \"{}\", which verify cannot check", name));
  }
  return problems;
}

// The lights a sheet says it is for (report.json's verification.lights.name), when that is a
// name verify can resolve without the folder's help: a built-in set or a device. A file named
// there may be gone or elsewhere, so such a sheet is checked under the LEDs unless --lights says.
std::string stated_lights(const nlohmann::json& report) {
  const auto* verification = report.contains("verification") ? &report["verification"] : nullptr;
  if (verification == nullptr || !verification->is_object() || !verification->contains("lights")) return {};
  const auto& lights = (*verification)["lights"];
  if (!lights.is_object() || !lights.contains("name") || !lights["name"].is_string()) return {};
  const std::string name = lights["name"].get<std::string>();
  const LightSpecKind kind = light_spec_kind(name);
  if (name.empty() || (kind != LightSpecKind::builtin && kind != LightSpecKind::device)) return {};
  return name;
}

}  // namespace

Result<PrintFolder> read_print_folder(const fs::path& dir) {
  PrintFolder folder;
  auto report = read_report(dir);
  if (!report) return report.error();
  folder.report = std::move(report).value();
  auto layers = report_layers(folder.report, dir);
  if (!layers) return layers.error();

  auto png_file = inside(dir, "print.png");
  if (!png_file) return png_file.error().context("not a print folder");
  auto print_rgb = print::read_png(*png_file, print::PngPixels::rgb);
  if (!print_rgb) return fail(ErrorKind::invalid_input, print_rgb.error().message());
  folder.rgb8 = std::move(print_rgb).value();
  auto cmy = render::rgb8_to_cmy(folder.rgb8);
  if (!cmy) return cmy.error();
  folder.cmy = std::move(cmy).value();

  folder.problems = check_listed_files(folder.report, *layers);
  for (const Layer& layer : *layers) {
    auto file = inside(dir, mask_file(layer.name));
    if (!file) return file.error().context(fmt::format("failed to verify layer \"{}\"", layer.name));
    auto mask = print::read_png(*file, print::PngPixels::gray);
    if (!mask)
      return fail(ErrorKind::invalid_input,
                  mask.error().context(fmt::format("failed to verify layer \"{}\"", layer.name)).message());
    if (mask->size() != folder.cmy.size())
      return fail(ErrorKind::invalid_input,
                  fmt::format("mask of layer \"{}\" is {}x{} but print.png is {}x{}", layer.name, mask->cols,
                              mask->rows, folder.cmy.cols, folder.cmy.rows));
    cv::Mat binary;
    cv::threshold(*mask, binary, 127, 255, cv::THRESH_BINARY);
    folder.layers.push_back({layer.name, layer.ink, binary});
  }
  return folder;
}

Status erase_report_markers(const fs::path& dir, PrintFolder& folder) {
  // The sheet's photocheck markers are dark under every light but belong to no layer.
  const nlohmann::json& report = folder.report;
  if (!report.contains("markers")) return ok();
  auto markers = print::markers_from_json(report["markers"]);
  if (!markers) return markers.error().context("failed to read " + (dir / "report.json").string());
  const nlohmann::json page = report.value("page", nlohmann::json::object());
  const int dpi =
      page.is_object() && page.contains("dpi") && page["dpi"].is_number_integer() ? page["dpi"].get<int>() : 0;
  if (dpi <= 0)
    return fail(ErrorKind::invalid_input, "failed to read " + (dir / "report.json").string() + ": no page dpi");
  print::erase_markers(folder.cmy, *markers, dpi);
  return ok();
}

Result<optics::LightSet> judging_lights(const PrintFolder& folder, const VerifyOverrides& overrides) {
  std::string spec = overrides.lights.value_or(stated_lights(folder.report));
  if (spec.empty()) spec = std::string(kDefaultLights);
  return resolve_light_set(spec, LightSources{fs::current_path(), overrides.devices_dir, overrides.spectra_dir});
}

optics::Thresholds judging_thresholds(const VerifyOverrides& overrides) {
  optics::Thresholds thresholds = default_thresholds();
  thresholds.min_iou = overrides.min_iou.value_or(thresholds.min_iou);
  thresholds.max_leak = overrides.max_leak.value_or(thresholds.max_leak);
  return thresholds;
}

Result<VerifyOutcome> verify_print_dir(const fs::path& dir, const VerifyOverrides& overrides) {
  if (std::error_code ec; fs::exists(dir / kNetObjFile, ec)) {
    auto net = verify_net_dir(dir);
    if (!net) return net.error();
    VerifyOutcome outcome;
    outcome.judged_under = "net check";
    outcome.net_summary = std::move(net->summary);
    outcome.verdict.failures = std::move(net->failures);
    outcome.verdict.pass = net->pass;
    return outcome;
  }
  auto folder = read_print_folder(dir);
  if (!folder) return folder.error();
  std::vector<std::string> problems = std::move(folder->problems);
  for (std::string& p : check_pdf(dir, folder->rgb8)) problems.push_back(std::move(p));
  for (std::string& p : check_previews(dir, folder->cmy)) problems.push_back(std::move(p));

  VerifyOutcome outcome;
  outcome.model = overrides.model.value_or(default_model());
  const optics::Thresholds thresholds = judging_thresholds(overrides);
  if (Status s = erase_report_markers(dir, *folder); !s) return s.error();
  auto lights = judging_lights(*folder, overrides);
  if (!lights) return lights.error();
  outcome.lights = lights->name;
  outcome.judged_under = describe_judging(outcome.model, *lights);
  auto verdict = verify_under(folder->cmy, folder->layers, outcome.model, *lights, thresholds);
  if (!verdict) return verdict.error().context("failed to verify " + dir.string());
  outcome.verdict = std::move(verdict).value();
  for (std::string& p : problems) outcome.verdict.failures.push_back(std::move(p));
  outcome.verdict.pass = outcome.verdict.failures.empty();
  return outcome;
}

}  // namespace ae::app
