// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/app/light_log.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <optional>

#include "common/files/read_file.h"

namespace ae::app {
namespace {

// A light log is a few lines per second for months at most; 256 MiB is far beyond any real one.
constexpr std::uintmax_t kMaxLogBytes = std::uintmax_t{256} << 20;

Error line_error(const std::string& where, int line, const std::string& what) {
  return Error{ErrorKind::invalid_input, fmt::format("{}:{}: {}", where, line, what)};
}

std::string_view trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t\r");
  return s.substr(first, last - first + 1);
}

// A number field: present, a number, finite (JSON has no NaN literal, but a huge exponent parses
// to inf), within [lo, hi].
Result<double> number(const nlohmann::json& j, const char* key, bool required, double fallback, double lo, double hi,
                      const std::string& where, int line) {
  if (!j.contains(key)) {
    if (required) return line_error(where, line, fmt::format("missing \"{}\"", key));
    return fallback;
  }
  const nlohmann::json& value = j.at(key);
  if (!value.is_number())
    return line_error(where, line, fmt::format("\"{}\" must be a number, not {}", key, value.dump()));
  const double v = value.get<double>();
  if (!std::isfinite(v)) return line_error(where, line, fmt::format("\"{}\" is not a finite number", key));
  if (v < lo || v > hi) return line_error(where, line, fmt::format("\"{}\" {} is outside {}..{}", key, v, lo, hi));
  return v;
}

}  // namespace

double max_difference(const LightLevels& a, const LightLevels& b) {
  return std::max({std::fabs(a.r - b.r), std::fabs(a.g - b.g), std::fabs(a.b - b.b), std::fabs(a.w - b.w)});
}

Result<LightLog> parse_light_log(std::string_view text, const std::string& where) {
  LightLog log;
  log.where = where;
  int line_no = 0;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    const std::size_t nl = text.find('\n', pos);
    const std::string_view raw = text.substr(pos, nl == std::string_view::npos ? std::string_view::npos : nl - pos);
    pos = nl == std::string_view::npos ? text.size() + 1 : nl + 1;
    ++line_no;
    const std::string_view line = trim(raw);
    if (line.empty()) continue;
    const nlohmann::json j = nlohmann::json::parse(line, nullptr, /*allow_exceptions=*/false);
    if (j.is_discarded()) return line_error(where, line_no, "not valid JSON");
    if (!j.is_object()) return line_error(where, line_no, "not a JSON object");
    LightLogLine entry;
    entry.line = line_no;
    auto t = number(j, "t", true, 0, 0, kMaxLogSeconds, where, line_no);
    if (!t) return t.error();
    entry.t = *t;
    if (!log.lines.empty() && entry.t < log.lines.back().t)
      return line_error(where, line_no,
                        fmt::format("\"t\" goes backwards: {} after {} (line {})", entry.t, log.lines.back().t,
                                    log.lines.back().line));
    double* fields[] = {&entry.light.r, &entry.light.g, &entry.light.b, &entry.light.w};
    const char* keys[] = {"r", "g", "b", "w"};
    for (int i = 0; i < 4; ++i) {
      auto v = number(j, keys[i], /*required=*/i < 3, 0, 0, 1, where, line_no);
      if (!v) return v.error();
      *fields[i] = *v;
    }
    for (const char* key : {"device", "map"}) {
      if (!j.contains(key)) continue;
      const nlohmann::json& value = j.at(key);
      if (!value.is_string() || value.get<std::string>().empty())
        return line_error(where, line_no, fmt::format("\"{}\" must be a device family or map name", key));
      const std::string device = value.get<std::string>();
      if (!log.device.empty() && device != log.device)
        return line_error(where, line_no,
                          fmt::format("\"{}\" \"{}\" differs from \"{}\" earlier: one log records one lamp", key,
                                      device, log.device));
      log.device = device;
    }
    log.lines.push_back(entry);
  }
  if (log.lines.empty())
    return fail(ErrorKind::invalid_input, fmt::format("{}: the light log is empty (no light state recorded)", where));
  return log;
}

Result<LightLog> read_light_log(const std::filesystem::path& file) {
  auto text = files::read_file(file, kMaxLogBytes);
  if (!text) return text.error().context("failed to read the light log");
  return parse_light_log(*text, file.string());
}

Status check_step_options(const StepOptions& o) {
  if (!(std::isfinite(o.tolerance) && o.tolerance >= 0 && o.tolerance < 1))
    return fail(ErrorKind::invalid_input, fmt::format("step tolerance {} must be in [0, 1)", o.tolerance));
  if (!(std::isfinite(o.min_seconds) && o.min_seconds > 0 && o.min_seconds <= kMaxLogSeconds))
    return fail(ErrorKind::invalid_input, fmt::format("minimum step time {} s must be positive", o.min_seconds));
  return ok();
}

Result<std::vector<SteadyStep>> steady_steps(const LightLog& log, const StepOptions& options) {
  if (Status s = check_step_options(options); !s) return s.error();
  std::vector<SteadyStep> steps;
  const auto& lines = log.lines;
  std::size_t first = 0;
  while (first < lines.size()) {
    std::size_t next = first + 1;  // the first line outside the run
    while (next < lines.size() && max_difference(lines[next].light, lines[first].light) <= options.tolerance) ++next;
    const double end = next < lines.size() ? lines[next].t : lines.back().t;
    // The colour held longest; each line holds until the next one (the last until the run's end).
    std::size_t longest = first;
    double longest_s = -1;
    for (std::size_t i = first; i < next; ++i) {
      const double held = (i + 1 < next ? lines[i + 1].t : end) - lines[i].t;
      if (held > longest_s) longest_s = held, longest = i;
    }
    SteadyStep step;
    step.light = lines[longest].light;
    // Steady from the first line at that colour to the first line after the last one at it: the
    // fade's tail before and the next fade's first samples after (within the tolerance) are not.
    std::size_t reached = first, left = longest;
    while (!(lines[reached].light == step.light)) ++reached;
    for (std::size_t i = longest; i < next; ++i)
      if (lines[i].light == step.light) left = i;
    step.start = lines[reached].t;
    step.end = left + 1 < lines.size() ? lines[left + 1].t : end;
    step.first_line = lines[first].line;
    step.last_line = lines[next - 1].line;
    for (std::size_t i = reached; i <= left; ++i) {
      step.peak.r = std::max(step.peak.r, lines[i].light.r);
      step.peak.g = std::max(step.peak.g, lines[i].light.g);
      step.peak.b = std::max(step.peak.b, lines[i].light.b);
      step.peak.w = std::max(step.peak.w, lines[i].light.w);
    }
    if (step.seconds() >= options.min_seconds) steps.push_back(step);
    first = next;
  }
  return steps;
}

std::string light_name(const LightLevels& l) {
  const double top = std::max({l.r, l.g, l.b, l.w});
  if (top <= 0) return "off";
  const double rgb_top = std::max({l.r, l.g, l.b});
  if (l.w >= rgb_top || (std::min({l.r, l.g, l.b}) >= 0.8 * rgb_top)) return "white";
  const std::pair<double, const char*> channels[] = {{l.r, "red"}, {l.g, "green"}, {l.b, "blue"}};
  for (const auto& [level, name] : channels) {
    if (level != rgb_top) continue;
    double second = l.w;
    for (const auto& [other, other_name] : channels)
      if (other_name != name) second = std::max(second, other);
    return second <= 0.5 * level ? name : "rgb";
  }
  return "rgb";
}

std::string describe(const LightLevels& l) {
  return fmt::format("r {:.3f} g {:.3f} b {:.3f} w {:.3f}", l.r, l.g, l.b, l.w);
}

}  // namespace ae::app
