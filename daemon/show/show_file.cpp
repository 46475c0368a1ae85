// SPDX-License-Identifier: GPL-2.0-or-later
#include "daemon/show/show_file.h"

#include <fmt/format.h>

#include <cmath>
#include <initializer_list>
#include <set>
#include <utility>

#include "common/config/config.h"
#include "common/files/read_file.h"
#include "daemon/show/print_report.h"
#include "daemon/show/safety.h"
#include "daemon/show/time.h"

namespace ae::show {
namespace {

using config::Table;

constexpr std::array<const char*, 7> kWeekdays = {"monday", "tuesday",  "wednesday", "thursday",
                                                  "friday", "saturday", "sunday"};

/// "HH:MM" -> seconds of the day (24:00 allowed as the end of the day).
std::optional<int> parse_clock(std::string_view s) {
  if (s.size() != 5 || s[2] != ':') return std::nullopt;
  for (std::size_t i : {0U, 1U, 3U, 4U})
    if (s[i] < '0' || s[i] > '9') return std::nullopt;
  const int h = (s[0] - '0') * 10 + (s[1] - '0');
  const int m = (s[3] - '0') * 10 + (s[4] - '0');
  if (m > 59 || h > 24 || (h == 24 && m != 0)) return std::nullopt;
  return h * 3600 + m * 60;
}

std::optional<Interval> parse_interval(std::string_view s) {
  const auto dash = s.find('-');
  if (dash == std::string_view::npos) return std::nullopt;
  const auto open = parse_clock(s.substr(0, dash));
  const auto close = parse_clock(s.substr(dash + 1));
  if (!open || !close || *close <= *open) return std::nullopt;
  return Interval{*open, *close};
}

std::optional<Date> parse_date(std::string_view s) {
  if (s.size() != 10 || s[4] != '-' || s[7] != '-') return std::nullopt;
  for (std::size_t i = 0; i < s.size(); ++i)
    if (i != 4 && i != 7 && (s[i] < '0' || s[i] > '9')) return std::nullopt;
  const auto num = [&](std::size_t from, std::size_t n) {
    int v = 0;
    for (std::size_t i = from; i < from + n; ++i) v = v * 10 + (s[i] - '0');
    return v;
  };
  Date d{num(0, 4), num(5, 2), num(8, 2)};
  if (d.year < 1970 || d.month < 1 || d.month > 12 || d.day < 1 || d.day > days_in_month(d.year, d.month))
    return std::nullopt;
  return d;
}

/// One of a few names (`closed = "dim"`, `role = "internal"`), or `fallback` when the key is absent.
template <typename E>
Result<E> choice(Table& t, std::string_view key, E fallback, std::initializer_list<std::pair<const char*, E>> names,
                 std::string_view what) {
  auto name = t.optional_string(key);
  if (!name) return name.error();
  if (!name->has_value()) return fallback;
  std::string known;
  for (const auto& [n, value] : names) {
    if (**name == n) return value;
    known += (known.empty() ? "" : " or ") + std::string{n};
  }
  return t.error_at(key, fmt::format("unknown {} \"{}\" ({})", what, **name, known));
}

constexpr std::initializer_list<std::pair<const char*, Transition>> kTransitions = {
    {"crossfade", Transition::crossfade}, {"fade_out_in", Transition::fade_out_in}};

Result<Schedule> parse_schedule(Table t) {
  Schedule s;
  // Naming any weekday closes the days not named; naming none keeps every day open.
  bool any_day = false;
  for (const char* day : kWeekdays) any_day = any_day || t.has(day);
  if (any_day)
    for (auto& day : s.week) day.clear();
  for (std::size_t day = 0; day < kWeekdays.size(); ++day) {
    auto hours = t.optional_strings(kWeekdays[day]);
    if (!hours) return hours.error();
    if (!hours->has_value()) continue;
    for (const std::string& h : **hours) {
      if (h == "closed") continue;
      if (h == "open") {
        s.week[day].push_back({0, 86400});
        continue;
      }
      auto iv = parse_interval(h);
      if (!iv) return t.error_at(kWeekdays[day], fmt::format("\"{}\" is not HH:MM-HH:MM (or \"closed\", \"open\")", h));
      for (const Interval& other : s.week[day])
        if (iv->open_s < other.close_s && other.open_s < iv->close_s)
          return t.error_at(kWeekdays[day], fmt::format("\"{}\" overlaps another interval of the day", h));
      s.week[day].push_back(*iv);
    }
  }
  auto dates = t.optional_strings("closed_dates");
  if (!dates) return dates.error();
  if (dates->has_value())
    for (const std::string& d : **dates) {
      auto date = parse_date(d);
      if (!date) return t.error_at("closed_dates", fmt::format("\"{}\" is not a date YYYY-MM-DD", d));
      s.closed_dates.push_back(*date);
    }
  auto closed =
      choice(t, "closed", ClosedMode::off, {{"off", ClosedMode::off}, {"dim", ClosedMode::dim}}, "closed mode");
  if (!closed) return closed.error();
  s.closed = *closed;
  auto dim = t.optional_number("dim_level", {0.0, 1.0});
  if (!dim) return dim.error();
  if (dim->has_value()) s.dim_level = **dim;
  if (auto done = t.finish(); !done) return done.error();
  return s;
}

/// A colour from `light = "red"` or `rgb = [r, g, b]` (exactly one of them).
Result<Colour> parse_colour(Table& t, std::string_view light_key, std::string_view rgb_key, bool required) {
  auto light = t.optional_string(light_key);
  if (!light) return light.error();
  auto rgb = t.optional_vec3(rgb_key, {0.0, 255.0});
  if (!rgb) return rgb.error();
  if (light->has_value() && rgb->has_value())
    return t.error_at(rgb_key, fmt::format("give either {} or {}, not both", light_key, rgb_key));
  if (rgb->has_value()) {
    Colour c{"rgb", {}};
    for (std::size_t i = 0; i < 3; ++i) {
      const double v = (**rgb)[i];
      if (v != std::floor(v)) return t.error_at(rgb_key, fmt::format("{} is not a whole number 0..255", v));
      c.rgb[i] = static_cast<int>(v);
    }
    return c;
  }
  if (light->has_value()) {
    auto c = named_colour(**light);
    if (!c)
      return t.error_at(light_key, fmt::format("unknown light \"{}\" ({} or rgb = [r, g, b])", **light, light_names()));
    return *c;
  }
  if (required) return t.error_here(fmt::format("missing {} (or {} = [r, g, b])", light_key, rgb_key));
  return Colour{};
}

Result<Millis> millis(Table& t, std::string_view key, Millis fallback, Millis min, Millis max) {
  auto v = t.optional_integer(key, min.count(), max.count());
  if (!v) return v.error();
  return v->has_value() ? Millis{**v} : fallback;
}

Result<Step> parse_step(Table t, Transition fallback) {
  Step s;
  s.line = t.line();
  auto colour = parse_colour(t, "light", "rgb", true);
  if (!colour) return colour.error();
  s.colour = *colour;
  auto dwell = t.integer("dwell_ms", 1, limits::max_dwell.count());
  if (!dwell) return dwell.error();
  s.dwell = Millis{*dwell};
  auto fade = millis(t, "fade_ms", Millis{0}, Millis{0}, limits::max_dwell);
  if (!fade) return fade.error();
  s.fade = *fade;
  auto dark = millis(t, "dark_ms", Millis{0}, Millis{0}, limits::max_dwell);
  if (!dark) return dark.error();
  s.dark = *dark;
  auto transition = choice(t, "transition", fallback, kTransitions, "transition");
  if (!transition) return transition.error();
  s.transition = *transition;
  const Millis used = s.transition == Transition::crossfade ? s.fade : 2 * s.fade + s.dark;
  if (used > s.dwell)
    return t.error_at(s.transition == Transition::crossfade ? "fade_ms" : "dark_ms",
                      s.transition == Transition::crossfade
                          ? fmt::format("fade_ms {} is longer than dwell_ms {}", s.fade.count(), s.dwell.count())
                          : fmt::format("fade out, dark and fade in ({} ms) are longer than dwell_ms {}", used.count(),
                                        s.dwell.count()));
  if (s.transition == Transition::crossfade && s.dark.count() != 0)
    return t.error_at("dark_ms", "dark_ms needs transition = \"fade_out_in\"");
  if (auto done = t.finish(); !done) return done.error();
  return s;
}

Result<Program> parse_program(Table t, const std::string& name) {
  Program p;
  p.name = name;
  p.line = t.line();
  auto fallback = choice(t, "transition", Transition::crossfade, kTransitions, "transition");
  if (!fallback) return fallback.error();
  auto steps = t.tables("steps");
  if (!steps) return steps.error();
  if (steps->empty()) return t.error_at("steps", fmt::format("program \"{}\" has no steps", name));
  if (steps->size() > limits::max_steps)
    return t.error_at("steps",
                      fmt::format("program \"{}\" has {} steps (at most {})", name, steps->size(), limits::max_steps));
  for (Table& st : *steps) {
    auto step = parse_step(std::move(st), *fallback);
    if (!step) return step.error();
    p.steps.push_back(*step);
  }
  if (auto done = t.finish(); !done) return done.error();
  if (auto safe = check_flashes(p); !safe) return t.error_here(safe.error().message());
  return p;
}

Result<LightConfig> parse_light(Table t) {
  LightConfig l;
  auto address = t.string("address");
  if (!address) return address.error();
  if (address->empty()) return t.error_at("address", "empty address");
  l.address = *address;
  auto role = choice(t, "role", Role::external, {{"external", Role::external}, {"internal", Role::internal}}, "role");
  if (!role) return role.error();
  l.role = *role;
  auto lux = t.optional_number("lux_at_full", {0.0, limits::max_lux});
  if (!lux) return lux.error();
  if (lux->has_value()) l.lux_at_full = **lux;
  if (auto done = t.finish(); !done) return done.error();
  return l;
}

}  // namespace

std::optional<Colour> named_colour(std::string_view light) {
  if (light == "red") return Colour{"red", {255, 0, 0}};
  if (light == "green") return Colour{"green", {0, 255, 0}};
  if (light == "blue") return Colour{"blue", {0, 0, 255}};
  if (light == "white") return Colour{"white", {255, 255, 255}};
  if (light == "off") return Colour{"off", {0, 0, 0}};
  return std::nullopt;
}

const char* light_names() { return "red, green, blue, white, off"; }

Millis Program::period() const {
  Millis total{0};
  for (const Step& s : steps) total += s.dwell;
  return total;
}

double Schedule::hours_per_week() const {
  double seconds = 0;
  for (const auto& day : week)
    for (const Interval& iv : day) seconds += iv.close_s - iv.open_s;
  return seconds / 3600.0;
}

std::string StationConfig::reveal_of(const Colour& c) const {
  std::string channel;
  if (c.rgb[0] > 0 && c.rgb[1] == 0 && c.rgb[2] == 0) channel = "red";
  if (c.rgb[0] == 0 && c.rgb[1] > 0 && c.rgb[2] == 0) channel = "green";
  if (c.rgb[0] == 0 && c.rgb[1] == 0 && c.rgb[2] > 0) channel = "blue";
  const auto it = reveals.find(channel);
  return it == reveals.end() ? std::string{} : it->second;
}

const StationConfig* ShowConfig::station(std::string_view name) const {
  for (const StationConfig& s : stations)
    if (s.name == name) return &s;
  return nullptr;
}

namespace {

/// "show.toml:2:10: api.listen": where `key` is (its table when absent), as error_at says it.
std::string key_location(const Table& table, std::string_view key) {
  std::string at = table.error_at(key, "").message();
  if (at.ends_with(": ")) at.resize(at.size() - 2);
  return at;
}

/// The [api] table (defaults when absent), with where each key is for later errors.
Result<ApiConfig> parse_api(Table& root, const std::filesystem::path& file) {
  ApiConfig out;
  out.listen_at = file.string() + ": api.listen";
  out.token_at = file.string() + ": api.token_file";
  auto api = root.optional_table("api");
  if (!api) return api.error();
  if (!api->has_value()) return out;
  Table& a = **api;
  out.listen_at = key_location(a, "listen");
  out.token_at = key_location(a, "token_file");
  auto listen = a.optional_string("listen");
  if (!listen) return listen.error();
  if (listen->has_value()) {
    if ((*listen)->empty() || (*listen)->find(':') == std::string::npos)
      return a.error_at("listen", fmt::format("\"{}\" is not HOST:PORT", **listen));
    out.listen = **listen;
  }
  auto token = a.optional_string("token_file");
  if (!token) return token.error();
  if (token->has_value()) {
    if ((*token)->empty()) return a.error_at("token_file", "empty path");
    std::filesystem::path p{**token};
    out.token_file = p.is_relative() ? file.parent_path() / p : p;
  }
  if (auto done = a.finish(); !done) return done.error();
  return out;
}

}  // namespace

Result<ShowConfig> parse_show(std::string_view text, const std::filesystem::path& file) {
  auto doc = config::parse(text, file.string());
  if (!doc) return doc.error();
  Table root = Table::root(*doc);
  ShowConfig show;
  show.file = file;
  auto api = parse_api(root, file);
  if (!api) return api.error();
  show.api = std::move(*api);

  auto hz = root.optional_integer("frame_hz", limits::min_frame_hz, limits::max_frame_hz);
  if (!hz) return hz.error();
  if (hz->has_value()) show.frame_hz = static_cast<int>(**hz);
  auto max_hold = millis(root, "max_hold_ms", show.max_hold, Millis{1}, limits::max_hold);
  if (!max_hold) return max_hold.error();
  show.max_hold = *max_hold;
  auto hold = millis(root, "hold_ms", show.default_hold, Millis{1}, show.max_hold);
  if (!hold) return hold.error();
  show.default_hold = *hold;
  auto override_fade = millis(root, "override_fade_ms", show.override_fade, Millis{0}, Millis{60000});
  if (!override_fade) return override_fade.error();
  show.override_fade = *override_fade;
  auto safe = parse_colour(root, "safe_state", "safe_rgb", false);
  if (!safe) return safe.error();
  show.safe_state = *safe;
  auto safe_fade = millis(root, "safe_fade_ms", show.safe_fade, Millis{0}, Millis{60000});
  if (!safe_fade) return safe_fade.error();
  show.safe_fade = *safe_fade;

  Schedule show_schedule;
  if (auto sched = root.optional_table("schedule"); !sched) {
    return sched.error();
  } else if (sched->has_value()) {
    auto s = parse_schedule(std::move(**sched));
    if (!s) return s.error();
    show_schedule = *s;
  }

  if (auto programs = root.optional_table("program"); !programs) {
    return programs.error();
  } else if (programs->has_value()) {
    Table& ps = **programs;
    for (const std::string& name : ps.keys()) {
      auto t = ps.table(name);
      if (!t) return t.error();
      auto p = parse_program(std::move(*t), name);
      if (!p) return p.error();
      show.programs.emplace(name, std::move(*p));
    }
  }

  auto stations = root.tables("station");
  if (!stations) return stations.error();
  if (stations->empty()) return root.error_here("no [[station]]: a show needs at least one");
  if (stations->size() > limits::max_stations)
    return root.error_at("station", fmt::format("{} stations (at most {})", stations->size(), limits::max_stations));
  std::set<std::string, std::less<>> names;
  for (Table& t : *stations) {
    StationConfig st;
    st.line = t.line();
    auto name = t.string("name");
    if (!name) return name.error();
    if (name->empty()) return t.error_at("name", "empty station name");
    st.name = *name;
    const std::string who = fmt::format("station \"{}\"", st.name);
    if (!names.insert(st.name).second) return t.error_at("name", who + ": a second station of that name");
    auto lights = t.tables("lights");
    if (!lights) return lights.error();
    if (lights->empty()) return t.error_at("lights", who + ": no lights");
    if (lights->size() > limits::max_lights)
      return t.error_at("lights", fmt::format("{}: {} lights (at most {})", who, lights->size(), limits::max_lights));
    for (Table& lt : *lights) {
      auto l = parse_light(std::move(lt));
      if (!l) return l.error();
      st.lights.push_back(*l);
    }
    auto program = t.string("program");
    if (!program) return program.error();
    if (!show.programs.contains(*program)) {
      std::string hint;
      std::size_t best = 3;
      for (const auto& [known, p] : show.programs)
        if (const std::size_t d = config::edit_distance(*program, known); d < best) {
          best = d;
          hint = fmt::format(" (did you mean \"{}\"?)", known);
        }
      return t.error_at("program", fmt::format("{}: unknown program \"{}\"{}", who, *program, hint));
    }
    st.program = *program;
    auto print = t.optional_string("print");
    if (!print) return print.error();
    if (print->has_value()) {
      if ((*print)->empty()) return t.error_at("print", who + ": empty print folder");
      std::filesystem::path p{**print};
      st.print = p.is_relative() ? file.parent_path() / p : p;
    }
    st.schedule = show_schedule;
    if (auto sched = t.optional_table("schedule"); !sched) {
      return sched.error();
    } else if (sched->has_value()) {
      auto s = parse_schedule(std::move(**sched));
      if (!s) return s.error();
      st.schedule = *s;
    }
    auto button = t.optional_string("button");
    if (!button) return button.error();
    auto reveals = t.optional_string("button_reveals");
    if (!reveals) return reveals.error();
    auto button_hold = millis(t, "hold_ms", show.default_hold, Millis{1}, show.max_hold);
    if (!button_hold) return button_hold.error();
    if (button->has_value()) {
      if ((*button)->empty()) return t.error_at("button", who + ": empty button address");
      if (!reveals->has_value())
        return t.error_at("button", who + ": a button needs button_reveals (a light or a structure)");
      ButtonConfig b;
      b.address = **button;
      b.hold = *button_hold;
      if (auto c = named_colour(**reveals)) {
        b.reveals = *c;
      } else {
        b.structure = **reveals;  // a structure: resolved against the print report by read_show
        if (!st.print)
          return t.error_at("button_reveals",
                            fmt::format("{}: unknown light \"{}\" ({}), and no print folder to find a structure in",
                                        who, **reveals, light_names()));
      }
      st.button = b;
    } else if (reveals->has_value()) {
      return t.error_at("button_reveals", who + ": button_reveals without a button");
    } else if (t.has("hold_ms")) {
      return t.error_at("hold_ms", who + ": hold_ms (the button's hold) without a button");
    }
    if (auto done = t.finish(); !done) return done.error();
    show.stations.push_back(std::move(st));
  }
  if (auto done = root.finish(); !done) return done.error();
  return show;
}

Result<ShowConfig> read_show(const std::filesystem::path& file) {
  constexpr std::uintmax_t kMaxShowBytes = 16U << 20U;
  auto text = files::read_file(file, kMaxShowBytes);  // refuses folders, FIFOs and huge files, naming the file
  if (!text) return text.error();
  auto show = parse_show(*text, file);
  if (!show) return show.error();
  for (StationConfig& st : show->stations) {
    if (!st.print) continue;
    const std::string where =
        fmt::format("{}:{}: station \"{}\": print \"{}\"", file.string(), st.line, st.name, st.print->string());
    auto reveals = read_print_report(*st.print);
    if (!reveals) return reveals.error().context(where);
    st.reveals = std::move(*reveals);
    if (st.button && !st.button->structure.empty()) {
      for (const auto& [light, structure] : st.reveals)
        if (structure == st.button->structure) st.button->reveals = *named_colour(light);
      if (st.button->reveals.light == "off")
        return fail(ErrorKind::invalid_input, fmt::format("{}: button_reveals \"{}\" is not a structure of the print",
                                                          where, st.button->structure));
    }
  }
  return show;
}

}  // namespace ae::show
