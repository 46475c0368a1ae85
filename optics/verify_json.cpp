// SPDX-License-Identifier: GPL-2.0-or-later
// report.json form of a verification verdict. Reading never throws: every missing or mistyped
// field is an error naming where it is.
#include <limits>

#include <fmt/format.h>

#include "optics/verify.h"

namespace ae::optics {

namespace {

using nlohmann::json;

Result<double> number(const json& j, const char* key, const std::string& where) {
  if (!j.contains(key)) return fail(fmt::format("{}: missing \"{}\"", where, key));
  // nlohmann writes NaN (an SSIM of a degenerate image) as null; read it back as NaN.
  if (j[key].is_null()) return std::numeric_limits<double>::quiet_NaN();
  if (!j[key].is_number()) return fail(fmt::format("{}: \"{}\" must be a number", where, key));
  return j[key].get<double>();
}

Result<bool> boolean(const json& j, const char* key, const std::string& where) {
  if (!j.contains(key)) return fail(fmt::format("{}: missing \"{}\"", where, key));
  if (!j[key].is_boolean()) return fail(fmt::format("{}: \"{}\" must be true or false", where, key));
  return j[key].get<bool>();
}

Result<std::string> text(const json& j, const char* key, const std::string& where) {
  if (!j.contains(key)) return fail(fmt::format("{}: missing \"{}\"", where, key));
  if (!j[key].is_string()) return fail(fmt::format("{}: \"{}\" must be a string", where, key));
  return j[key].get<std::string>();
}

// A layer name → number object such as "leak_by_layer".
Result<std::map<std::string, double>> leaks(const json& j, const char* key, const std::string& where) {
  if (!j.contains(key) || !j[key].is_object()) return fail(fmt::format("{}: \"{}\" must be an object", where, key));
  std::map<std::string, double> out;
  for (const auto& [other, value] : j[key].items()) {
    if (!value.is_number()) return fail(fmt::format("{}: {} \"{}\" must be a number", where, key, other));
    out[other] = value.get<double>();
  }
  return out;
}

json leaks_json(const std::map<std::string, double>& leaks) {
  json out = json::object();
  for (const auto& [other, value] : leaks) out[other] = value;
  return out;
}

#define AE_JSON_GET(var, expr) \
  auto var##_r = (expr);       \
  if (!var##_r) return var##_r.error();

Result<LayerFigures> figures_from_json(const json& j, const std::string& where) {
  if (!j.is_object()) return fail(where + ": must be an object");
  LayerFigures f;
  AE_JSON_GET(layer, text(j, "layer", where))
  AE_JSON_GET(light, text(j, "light", where))
  AE_JSON_GET(ink, text(j, "ink", where))
  AE_JSON_GET(rule, text(j, "rule", where))
  AE_JSON_GET(coverage, number(j, "coverage", where))
  AE_JSON_GET(ink_luminance, number(j, "ink_luminance", where))
  AE_JSON_GET(background, number(j, "background", where))
  AE_JSON_GET(structure_luminance, number(j, "structure_luminance", where))
  AE_JSON_GET(contrast, number(j, "contrast", where))
  AE_JSON_GET(threshold, number(j, "threshold", where))
  AE_JSON_GET(iou, number(j, "iou", where))
  AE_JSON_GET(dice, number(j, "dice", where))
  AE_JSON_GET(iou_single, number(j, "iou_single", where))
  AE_JSON_GET(dice_single, number(j, "dice_single", where))
  AE_JSON_GET(ssim, number(j, "ssim", where))
  AE_JSON_GET(revealed, boolean(j, "revealed", where))
  AE_JSON_GET(leak_ok, boolean(j, "leak_ok", where))
  f.layer = *layer_r;
  f.light = *light_r;
  f.ink = *ink_r;
  f.rule = *rule_r;
  f.coverage = *coverage_r;
  f.ink_luminance = *ink_luminance_r;
  f.background = *background_r;
  f.structure_luminance = *structure_luminance_r;
  f.contrast = *contrast_r;
  f.threshold = *threshold_r;
  f.iou = *iou_r;
  f.dice = *dice_r;
  f.iou_single = *iou_single_r;
  f.dice_single = *dice_single_r;
  f.ssim = *ssim_r;
  f.revealed = *revealed_r;
  f.leak_ok = *leak_ok_r;
  AE_JSON_GET(leak, leaks(j, "leak_by_layer", where))
  AE_JSON_GET(leak_outside, leaks(j, "leak_outside_by_layer", where))
  AE_JSON_GET(leak_matched, leaks(j, "leak_matched_by_layer", where))
  f.leak_by_layer = std::move(leak_r).value();
  f.leak_outside_by_layer = std::move(leak_outside_r).value();
  f.leak_matched_by_layer = std::move(leak_matched_r).value();
  return f;
}

#undef AE_JSON_GET

}  // namespace

json to_json(const Verdict& verdict) {
  json layers = json::array();
  for (const auto& f : verdict.layers) {
    layers.push_back({{"layer", f.layer},
                      {"light", f.light},
                      {"ink", f.ink},
                      {"rule", f.rule},
                      {"coverage", f.coverage},
                      {"ink_luminance", f.ink_luminance},
                      {"background", f.background},
                      {"structure_luminance", f.structure_luminance},
                      {"contrast", f.contrast},
                      {"threshold", f.threshold},
                      {"iou", f.iou},
                      {"dice", f.dice},
                      {"iou_single", f.iou_single},
                      {"dice_single", f.dice_single},
                      {"ssim", f.ssim},
                      {"leak_by_layer", leaks_json(f.leak_by_layer)},
                      {"leak_outside_by_layer", leaks_json(f.leak_outside_by_layer)},
                      {"leak_matched_by_layer", leaks_json(f.leak_matched_by_layer)},
                      {"revealed", f.revealed},
                      {"leak_ok", f.leak_ok}});
  }
  return {{"model", verdict.model},
          {"thresholds", {{"min_iou", verdict.thresholds.min_iou}, {"max_leak", verdict.thresholds.max_leak}}},
          {"pass", verdict.pass},
          {"failures", verdict.failures},
          {"layers", layers}};
}

Result<Verdict> verdict_from_json(const json& j) {
  const std::string where = "failed to read verdict";
  if (!j.is_object()) return fail(where + ": must be an object");
  Verdict v;
  auto model = text(j, "model", where);
  if (!model) return model.error();
  v.model = *model;
  auto pass = boolean(j, "pass", where);
  if (!pass) return pass.error();
  v.pass = *pass;
  if (!j.contains("thresholds") || !j["thresholds"].is_object())
    return fail(where + ": \"thresholds\" must be an object");
  auto min_iou = number(j["thresholds"], "min_iou", where + ": thresholds");
  if (!min_iou) return min_iou.error();
  auto max_leak = number(j["thresholds"], "max_leak", where + ": thresholds");
  if (!max_leak) return max_leak.error();
  v.thresholds = {*min_iou, *max_leak};
  if (!j.contains("failures") || !j["failures"].is_array()) return fail(where + ": \"failures\" must be an array");
  for (const auto& f : j["failures"]) {
    if (!f.is_string()) return fail(where + ": \"failures\" must hold strings");
    v.failures.push_back(f.get<std::string>());
  }
  if (!j.contains("layers") || !j["layers"].is_array()) return fail(where + ": \"layers\" must be an array");
  for (std::size_t i = 0; i < j["layers"].size(); ++i) {
    auto f = figures_from_json(j["layers"][i], fmt::format("{}: layers[{}]", where, i));
    if (!f) return f.error();
    v.layers.push_back(std::move(f).value());
  }
  return v;
}

}  // namespace ae::optics
