// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/app/verify_dir.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <opencv2/imgproc.hpp>

#include "pipeline/app/report.h"
#include "pipeline/print/read_png.h"
#include "pipeline/render/composite.h"

namespace ae::app {
namespace {

Result<nlohmann::json> read_report(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) return fail(fmt::format("failed to open \"{}\": not a print folder (no report.json)", file.string()));
  nlohmann::json report = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
  if (report.is_discarded()) return fail(fmt::format("failed to read \"{}\": not valid JSON", file.string()));
  if (!report.contains("layers") || !report["layers"].is_array())
    return fail(fmt::format("failed to read \"{}\": no \"layers\" list", file.string()));
  return report;
}

}  // namespace

Result<VerifyOutcome> verify_print_dir(const std::filesystem::path& dir, const VerifyOverrides& overrides) {
  auto report = read_report(dir / "report.json");
  if (!report) return report.error();

  auto print_rgb = print::read_png(dir / "print.png", print::PngPixels::rgb);
  if (!print_rgb) return print_rgb.error();
  const cv::Mat cmy = render::rgb8_to_cmy(*print_rgb);

  std::vector<optics::LayerSpec> layers;
  for (const auto& entry : (*report)["layers"]) {
    const std::string name = entry.value("name", "");
    const auto ink = optics::parse_ink(entry.value("ink", ""));
    if (name.empty() || !ink) return fail(fmt::format("failed to read \"{}\": a layer without a valid name and ink", (dir / "report.json").string()));
    auto mask = print::read_png(dir / entry.value("mask", "mask-" + name + ".png"), print::PngPixels::gray);
    if (!mask) return mask.error().context(fmt::format("failed to verify layer \"{}\"", name));
    if (mask->size() != cmy.size())
      return fail(fmt::format("mask of layer \"{}\" is {}x{} but print.png is {}x{}", name, mask->cols, mask->rows, cmy.cols, cmy.rows));
    cv::Mat binary;
    cv::threshold(*mask, binary, 127, 255, cv::THRESH_BINARY);
    layers.push_back({name, *ink, binary});
  }

  const auto& verification = (*report).value("verification", nlohmann::json::object());
  VerifyOutcome outcome;
  outcome.model = verification.value("judged_by", "ideal") == "measured" ? optics::InkModelKind::measured
                                                                         : optics::InkModelKind::ideal;
  if (overrides.model) outcome.model = *overrides.model;
  optics::Thresholds thresholds;
  thresholds.min_iou = overrides.min_iou.value_or(verification.value("min_iou", thresholds.min_iou));
  thresholds.max_leak = overrides.max_leak.value_or(verification.value("max_leak", thresholds.max_leak));

  auto verdict = verify_under(cmy, layers, outcome.model, judging_lights(outcome.model), thresholds);
  if (!verdict) return verdict.error().context("failed to verify " + dir.string());
  outcome.verdict = std::move(verdict).value();
  return outcome;
}

}  // namespace ae::app
