// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/app/verify_light_log.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "optics/lamp_light.h"
#include "optics/light.h"
#include "pipeline/app/light_sets.h"
#include "pipeline/app/verification.h"

namespace ae::app {
namespace {

namespace fs = std::filesystem;

constexpr const char* kPrimaries[] = {"red", "green", "blue"};

// Where each step's light comes from: a lamp's channels (any levels), else the print's light set
// (exact at pure levels; its spectra, where it has them, for mixed levels).
struct LightSource {
  std::string description;  // "lamp wirenboard-mrgb (from the log)"
  std::string name;         // prefix of the rendered lights' names
  std::optional<optics::LampEmission> lamp;
  bool lamp_is_set = false;  // `lamp` was made from the print's set's spectra
  optics::LightSet set;      // the print's lights
  optics::InkSpectra inks;
};

// The print's set as a lamp, when each of its lights carries its spectrum (built-in LEDs and gels,
// devices, CSV files; not an ink file, whose lights are fitted primaries only).
std::optional<optics::LampEmission> set_as_lamp(const optics::LightSet& set) {
  optics::LampEmission lamp;
  lamp.name = set.name;
  for (std::size_t i = 0; i < 3; ++i) {
    const auto it = set.by_primary.find(kPrimaries[i]);
    if (it == set.by_primary.end() || !it->second.spectrum) return std::nullopt;
    lamp.channels[i].emission = *it->second.spectrum;
  }
  return lamp;
}

Result<LightSource> light_source(const PrintFolder& folder, const VerifyOverrides& overrides,
                                 const LightLogCheck& check, const LightLog& log) {
  LightSource source;
  const LightSources where{fs::current_path(), overrides.devices_dir, overrides.spectra_dir};
  auto set = judging_lights(folder, overrides);
  if (!set) return set.error();
  source.set = std::move(set).value();
  std::string lamp_spec;
  if (check.lamp) {
    lamp_spec = *check.lamp;
    source.description = fmt::format("lamp {} (from --lamp)", lamp_spec);
  } else if (!log.device.empty()) {
    lamp_spec = log.device;
    source.description = fmt::format("lamp {} (named by the log)", lamp_spec);
  }
  if (!lamp_spec.empty()) {
    auto lamp = resolve_lamp(lamp_spec, where);
    if (!lamp) return lamp.error();
    source.lamp = std::move(lamp).value();
    source.name = lamp_spec;
  } else {
    source.lamp = set_as_lamp(source.set);
    source.lamp_is_set = true;
    source.name = source.set.name;
    source.description = fmt::format("the print's lights {}, scaled by the logged levels", source.set.name);
  }
  if (source.lamp) {
    // The log holds emitted light (after the device's response curve), so each channel is linear here.
    for (optics::LampChannel& channel : source.lamp->channels) channel.gamma = 1.0;
    auto inks = ink_spectra(where);
    if (!inks) return inks.error();
    source.inks = std::move(inks).value();
  }
  return source;
}

std::uint16_t level16(double v) {
  return static_cast<std::uint16_t>(std::lround(std::clamp(v, 0.0, 1.0) * fw::kLevelMax));
}

bool pure(const LightLevels& l, const char* primary) {
  const double others[] = {std::string_view(primary) == "red" ? 0 : l.r, std::string_view(primary) == "green" ? 0 : l.g,
                           std::string_view(primary) == "blue" ? 0 : l.b, l.w};
  return std::all_of(std::begin(others), std::end(others), [](double v) { return v == 0.0; });
}

// The light of `source` at `levels`, playing `primary` (the verifier pairs each light with the
// primary it stands for; a leaking light still stands for the step's primary, and its leak shows in
// the measured figures).
Result<optics::Light> light_at(const LightSource& source, const LightLevels& levels, const std::string& primary) {
  if (source.lamp_is_set && pure(levels, primary.c_str())) return source.set.by_primary.at(primary);
  if (!source.lamp)
    return fail(ErrorKind::invalid_input,
                fmt::format("cannot render {} with the lights {}: they carry no spectra (an ink file), so only pure "
                            "red, green or blue levels can be judged; give --lamp",
                            describe(levels), source.set.name));
  const fw::Rgbw16 drive{level16(levels.r), level16(levels.g), level16(levels.b), level16(levels.w)};
  auto light = optics::lamp_light(*source.lamp, drive, source.inks);
  if (!light) return light.error();
  light->name = pure(levels, primary.c_str()) ? fmt::format("{}-{}", source.name, primary)
                                              : fmt::format("{} at {}", source.name, describe(levels));
  light->label = light->name;
  light->reveals = primary;
  return light;
}

// The lights verify_print is given for a step: the step's own for its primary, the source's pure
// channels for the others (rows of other lights are not read; mixed inks need two lights).
Result<std::map<std::string, optics::Light>> step_lights(const LightSource& source, optics::InkModelKind model,
                                                         const LightLevels& levels, const std::string& primary) {
  if (model == optics::InkModelKind::ideal) return judging_set(model, source.set).by_primary;
  std::map<std::string, optics::Light> lights;
  for (const char* p : kPrimaries) {
    LightLevels full;
    (std::string_view(p) == "red" ? full.r : std::string_view(p) == "green" ? full.g : full.b) = 1.0;
    auto light = light_at(source, p == primary ? levels : full, p);
    if (!light) return light.error();
    lights.emplace(p, std::move(light).value());
  }
  return lights;
}

std::vector<std::string> layers_revealed_by(const PrintFolder& folder, const std::string& primary) {
  std::vector<std::string> out;
  for (const optics::LayerSpec& layer : folder.layers) {
    const auto ps = optics::revealing_primaries(layer.ink);
    if (std::find(ps.begin(), ps.end(), primary) != ps.end()) out.push_back(layer.name);
  }
  return out;
}

// The other channels of a steady red, green or blue step: each must be exactly 0.
std::optional<std::string> leaking_channels(const SteadyStep& step, const std::string& primary) {
  std::vector<std::string> leaks;
  const std::pair<const char*, double> channels[] = {
      {"red", step.peak.r}, {"green", step.peak.g}, {"blue", step.peak.b}, {"white", step.peak.w}};
  for (const auto& [name, level] : channels)
    if (name != primary && level != 0.0) leaks.push_back(fmt::format("{} {:.6f}", name, level));
  if (leaks.empty()) return std::nullopt;
  return fmt::format(
      "the other channels are not exactly 0 during a steady {} step ({}): any leak brings back the "
      "hidden layers",
      primary, fmt::join(leaks, ", "));
}

Status judge_step(const optics::PreparedPrint& prepared, const LightSource& source, optics::InkModelKind model,
                  const optics::Thresholds& thresholds, StepVerdict& v) {
  auto lights = step_lights(source, model, v.step.light, v.light);
  if (!lights) {
    v.failures.push_back(lights.error().message());
    return ok();
  }
  const optics::Light& light = lights->at(v.light);
  v.light_used = light.name;
  auto verdict = optics::verify_print(prepared, *lights, model, thresholds);
  if (!verdict) return verdict.error();
  v.judged = true;
  v.iou = 1.0;
  for (const optics::LayerFigures& row : verdict->layers) {
    if (row.light != light.name) continue;
    v.iou = std::min(v.iou, row.iou);
    for (const auto& [other, leak] : row.leak_by_layer) v.leaks[other] = std::max(v.leaks[other], leak);
  }
  // optics's own words for this light's failures, and the print-wide ones (no ink, an empty mask).
  const std::string under = " under " + light.name;
  for (const std::string& failure : verdict->failures)
    if (failure.find(under) != std::string::npos || failure.find(" under ") == std::string::npos)
      v.failures.push_back(failure);
  return ok();
}

std::string step_label(const StepVerdict& v, std::size_t index) {
  return fmt::format("step {} ({:.3f}-{:.3f} s, {})", index + 1, v.step.start, v.step.end, v.light);
}

}  // namespace

Result<std::vector<std::optional<double>>> parse_schedule(std::string_view text) {
  std::vector<std::optional<double>> out;
  std::size_t pos = 0;
  while (true) {
    const std::size_t comma = text.find(',', pos);
    std::string item(text.substr(pos, comma == std::string_view::npos ? std::string_view::npos : comma - pos));
    item.erase(0, item.find_first_not_of(" \t"));
    item.erase(item.find_last_not_of(" \t") + 1);
    const std::string where = fmt::format("--schedule-check entry {}", out.size() + 1);
    if (item.empty()) return fail(ErrorKind::invalid_input, where + " is empty (give milliseconds or *)");
    if (item == "*") {
      out.emplace_back(std::nullopt);
    } else {
      char* end = nullptr;
      const double ms = std::strtod(item.c_str(), &end);
      if (end != item.c_str() + item.size() || !std::isfinite(ms) || ms <= 0 || ms / 1000 > kMaxLogSeconds)
        return fail(ErrorKind::invalid_input,
                    fmt::format("{} \"{}\" is not a positive number of milliseconds (or *)", where, item));
      out.emplace_back(ms / 1000);
    }
    if (comma == std::string_view::npos) break;
    pos = comma + 1;
  }
  return out;
}

Result<LightLogOutcome> verify_light_log(const fs::path& dir, const VerifyOverrides& overrides,
                                         const LightLogCheck& check) {
  if (Status s = check_step_options(check.steps); !s) return s.error();
  auto log = read_light_log(check.log);  // first: a bad log is named before any image is read
  if (!log) return log.error();
  auto steps = steady_steps(*log, check.steps);
  if (!steps) return steps.error();
  auto folder = read_print_folder(dir);
  if (!folder) return folder.error();
  if (Status s = erase_report_markers(dir, *folder); !s) return s.error();
  auto source = light_source(*folder, overrides, check, *log);
  if (!source) return source.error();
  const optics::InkModelKind model = overrides.model.value_or(default_model());
  const optics::Thresholds thresholds = judging_thresholds(overrides);
  auto prepared = prepare_verification(folder->cmy, folder->layers, source->set);
  if (!prepared) return prepared.error().context("failed to verify " + dir.string());

  LightLogOutcome outcome;
  outcome.judged_under = fmt::format("{} model, {}", optics::name(model), source->description);
  for (const SteadyStep& step : *steps) {
    StepVerdict v;
    v.step = step;
    v.light = light_name(step.light);
    const bool primary = v.light == "red" || v.light == "green" || v.light == "blue";
    if (!primary) {
      v.note = v.light == "off"     ? "off: reveals nothing, not judged"
               : v.light == "white" ? "white: shows every layer at once, not judged"
                                    : fmt::format("a mix ({}): not a reveal, not judged", describe(step.light));
    } else {
      v.reveals = layers_revealed_by(*folder, v.light);
      if (auto leak = leaking_channels(step, v.light)) v.failures.push_back(*leak);
      if (v.reveals.empty())
        v.note = fmt::format("no layer of this print is revealed by {}, not judged", v.light);
      else if (Status s = judge_step(*prepared, *source, model, thresholds, v); !s)
        return s.error().context("failed to verify " + step_label(v, outcome.steps.size()));
    }
    outcome.steps.push_back(std::move(v));
  }
  if (check.schedule) {
    if (check.schedule->size() != outcome.steps.size()) {
      outcome.failures.push_back(
          fmt::format("the schedule has {} step(s) but the log {} steady step(s) of at least "
                      "{:g} s",
                      check.schedule->size(), outcome.steps.size(), check.steps.min_seconds));
    } else {
      for (std::size_t i = 0; i < outcome.steps.size(); ++i) {
        const auto& expected = (*check.schedule)[i];
        StepVerdict& v = outcome.steps[i];
        if (expected && std::fabs(v.step.seconds() - *expected) > kScheduleToleranceSeconds)
          v.failures.push_back(fmt::format("it lasted {:.3f} s, the schedule says {:.3f} s (more than {:g} ms off)",
                                           v.step.seconds(), *expected, kScheduleToleranceSeconds * 1000));
      }
    }
  }
  if (outcome.steps.empty())
    outcome.failures.push_back(
        fmt::format("{} holds no steady step of at least {:g} s: nothing was shown long enough "
                    "to judge",
                    log->where, check.steps.min_seconds));
  for (std::size_t i = 0; i < outcome.steps.size(); ++i)
    for (const std::string& failure : outcome.steps[i].failures)
      outcome.failures.push_back(step_label(outcome.steps[i], i) + ": " + failure);
  outcome.pass = outcome.failures.empty();
  return outcome;
}

std::string format_step(const StepVerdict& v, std::size_t index) {
  std::string text = fmt::format("step {}  {:.3f}-{:.3f} s ({:.3f} s)  {:<5}", index + 1, v.step.start, v.step.end,
                                 v.step.seconds(), v.light);
  if (!v.reveals.empty()) text += fmt::format("  reveals {}", fmt::join(v.reveals, ", "));
  if (v.judged) {
    text += fmt::format("  IoU {:.3f}  leaks", v.iou);
    if (v.leaks.empty()) text += " none";
    for (const auto& [layer, leak] : v.leaks) text += fmt::format(" {} {:.3f}", layer, leak);
  }
  if (!v.note.empty()) text += "  (" + v.note + ")";
  text += v.failures.empty() ? "  ok" : "  FAIL";
  return text;
}

}  // namespace ae::app
