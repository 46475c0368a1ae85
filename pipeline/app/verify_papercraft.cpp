// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/app/verify_papercraft.h"

#include <cmath>
#include <map>
#include <tuple>

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include "common/files/read_file.h"
#include "optics/ink.h"
#include "optics/verify.h"
#include "pipeline/app/papercraft.h"
#include "pipeline/print/read_png.h"

namespace ae::app {
namespace {

using papercraft::Lighting;

// An 8-bit render's figures and the report's differ by the rounding of the PNG only.
constexpr double kIouTolerance = 0.02;

Result<nlohmann::json> read_report(const std::filesystem::path& dir) {
  const std::filesystem::path file = dir / "report.json";
  auto text = files::read_file(file, 64u << 20);
  if (!text) return text.error();
  try {
    return nlohmann::json::parse(*text);
  } catch (const nlohmann::json::exception& e) {
    return fail(ErrorKind::invalid_input, fmt::format("failed to read {}: not JSON ({})", file.string(), e.what()));
  }
}

Result<cv::Mat> read_gray(const std::filesystem::path& dir, const std::string& name, cv::Size size) {
  auto image = print::read_png(dir / name, print::PngPixels::gray);
  if (!image) return image.error();
  if (!size.empty() && image->size() != size)
    return fail(ErrorKind::invalid_input, fmt::format("{}: {} x {} pixels, the renders are {} x {}", name, image->cols,
                                                      image->rows, size.width, size.height));
  return image;
}

// The luminance of a lit render: the channel holding most of the light (a red light's render is
// red), sRGB-decoded; lit_rgb writes tint × L with the brightest tint channel 1.
Result<cv::Mat> read_luminance(const std::filesystem::path& dir, const std::string& name, const cv::Mat& silhouette) {
  auto rgb = print::read_png(dir / name, print::PngPixels::rgb);
  if (!rgb) return rgb.error();
  if (rgb->size() != silhouette.size())
    return fail(ErrorKind::invalid_input, fmt::format("{}: {} x {} pixels, silhouette.png {} x {}", name, rgb->cols,
                                                      rgb->rows, silhouette.cols, silhouette.rows));
  const cv::Scalar sums = cv::sum(*rgb);
  int k = 0;
  for (int i = 1; i < 3; ++i)
    if (sums[i] > sums[k]) k = i;
  optics::Light light;
  light.tint = {0, 0, 0};
  light.tint[std::size_t(k)] = 1;
  return papercraft::luminance_from_rgb8(*rgb, light);
}

std::string row_key(const std::string& layer, const std::string& primary, const std::string& lighting) {
  return layer + "/" + primary + "/" + lighting;
}

}  // namespace

bool is_papercraft_dir(const std::filesystem::path& dir) {
  auto report = read_report(dir);
  return report && report->is_object() && report->contains("lit_renders");
}

Result<PapercraftVerification> verify_papercraft_dir(const std::filesystem::path& dir,
                                                     const papercraft::RevealThresholds& thresholds) {
  auto report = read_report(dir);
  if (!report) return report.error().context("failed to verify " + dir.string());
  const auto bad = [&](const std::string& what) {
    return fail(ErrorKind::invalid_input, fmt::format("failed to verify {}: report.json: {}", dir.string(), what));
  };
  if (!report->is_object() || !report->contains("lit_renders") || !(*report)["lit_renders"].is_object())
    return bad("no \"lit_renders\" object (not a papercraft folder)");
  const nlohmann::json& lit = (*report)["lit_renders"];
  if (!report->contains("layers") || !(*report)["layers"].is_array() || (*report)["layers"].empty())
    return bad("no \"layers\" array");
  std::vector<papercraft::LitLayer> layers;
  for (const nlohmann::json& layer : (*report)["layers"]) {
    if (!layer.is_object() || !layer.contains("name") || !layer["name"].is_string() || !layer.contains("ink") ||
        !layer["ink"].is_string())
      return bad("a layer without a \"name\" and an \"ink\"");
    const std::string name = layer["name"].get<std::string>();
    const auto ink = optics::parse_ink(layer["ink"].get<std::string>());
    if (!ink) return bad(fmt::format("layer \"{}\" has an unknown ink \"{}\"", name, layer["ink"].get<std::string>()));
    if (name.empty() || name.find('/') != std::string::npos || name.front() == '.')
      return bad(fmt::format("layer name \"{}\" is not a file name", name));
    layers.push_back({name, *ink});
  }

  auto silhouette = read_gray(dir, kSilhouetteFile, {});
  if (!silhouette) return silhouette.error().context("failed to verify " + dir.string());
  const cv::Size size = silhouette->size();
  std::vector<cv::Mat> masks, wrapped;
  bool have_wrapped = true;
  for (const papercraft::LitLayer& layer : layers) {
    auto mask = read_gray(dir, projected_mask_file(layer.name), size);
    if (!mask) return mask.error().context("failed to verify " + dir.string());
    masks.push_back(*mask);
    if (!std::filesystem::exists(dir / wrapped_mask_file(layer.name))) have_wrapped = false;
  }
  if (have_wrapped)
    for (const papercraft::LitLayer& layer : layers) {
      auto mask = read_gray(dir, wrapped_mask_file(layer.name), size);
      if (!mask) return mask.error().context("failed to verify " + dir.string());
      wrapped.push_back(*mask);
    }

  // The figures the report claims, by layer, primary and lighting.
  std::map<std::string, const nlohmann::json*> claimed;
  for (const char* lighting : {"external", "internal"}) {
    if (!lit.contains(lighting) || !lit[lighting].is_object() || !lit[lighting].contains("rows") ||
        !lit[lighting]["rows"].is_array())
      return bad(fmt::format("lit_renders.{} has no \"rows\"", lighting));
    for (const nlohmann::json& row : lit[lighting]["rows"])
      if (row.is_object() && row.contains("layer") && row["layer"].is_string() && row.contains("primary") &&
          row["primary"].is_string())
        claimed[row_key(row["layer"].get<std::string>(), row["primary"].get<std::string>(), lighting)] = &row;
  }

  PapercraftVerification out;
  for (const Lighting lighting : {Lighting::external, Lighting::internal}) {
    papercraft::RevealInput input;
    input.lighting = lighting;
    input.silhouette = *silhouette;
    input.layers = layers;
    input.masks = masks;
    input.wrapped = wrapped;
    for (const papercraft::LitLayer& layer : layers)
      for (const std::string& primary : optics::revealing_primaries(layer.ink)) {
        if (input.luminance.count(primary)) continue;
        auto l = read_luminance(dir, lit_render_file(lighting, primary), *silhouette);
        if (!l) return l.error().context("failed to verify " + dir.string());
        input.luminance[primary] = *l;
      }
    auto figures = papercraft::reveal_figures(input, thresholds);
    if (!figures) return figures.error().context("failed to verify " + dir.string());
    for (const std::string& f : figures->failures) out.failures.push_back(f);
    for (const papercraft::RevealRow& row : figures->rows) {
      const auto it = claimed.find(row_key(row.layer, row.primary, row.lighting));
      if (it == claimed.end()) {
        out.failures.push_back(
            fmt::format("report.json has no figures for {} under {} light ({})", row.layer, row.primary, row.lighting));
        continue;
      }
      const nlohmann::json& c = *it->second;
      const bool iou_ok =
          c.contains("iou") && c["iou"].is_number() && std::abs(c["iou"].get<double>() - row.iou) <= kIouTolerance;
      if (!iou_ok)
        out.failures.push_back(fmt::format("report.json claims {} IoU {} under {} light ({}), the files give {:.3f}",
                                           row.layer, c.contains("iou") ? c["iou"].dump() : "nothing", row.primary,
                                           row.lighting, row.iou));
      if (!c.contains("revealed") || !c["revealed"].is_boolean() || c["revealed"].get<bool>() != row.revealed)
        out.failures.push_back(fmt::format("report.json claims {} is {}revealed under {} light ({}), the files say {}",
                                           row.layer, c.contains("revealed") && c["revealed"] == true ? "" : "not ",
                                           row.primary, row.lighting, row.revealed ? "it is" : "it is not"));
    }
    (lighting == Lighting::external ? out.external : out.internal) = std::move(figures).value();
  }
  if (!lit.contains("pass") || !lit["pass"].is_boolean() ||
      lit["pass"].get<bool>() != (out.external.pass && out.internal.pass))
    out.failures.push_back("report.json's lit_renders.pass disagrees with the files");
  out.pass = out.failures.empty();
  return out;
}

Status check_papercraft_dir(const std::filesystem::path& dir, const papercraft::RevealThresholds& thresholds) {
  auto verification = verify_papercraft_dir(dir, thresholds);
  if (!verification) return verification.error();
  if (verification->pass) return ok();
  std::string message = fmt::format("{} does not pass its lit-render check:", dir.string());
  for (const std::string& f : verification->failures) message += "\n  " + f;
  return fail(ErrorKind::failed, message);
}

}  // namespace ae::app
