// SPDX-License-Identifier: GPL-2.0-or-later
#include "daemon/show/engine.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <utility>

#include "daemon/show/fade_curve.h"

namespace ae::show {
namespace {

using Perceptual = std::array<double, 3>;

// Layer keys: fixed ones below kFirstHoldId, holds count up from it.
constexpr std::uint64_t kShowKey = 1;
constexpr std::uint64_t kClosedKey = 2;
constexpr std::uint64_t kSafeKey = 3;
constexpr std::uint64_t kFirstHoldId = 16;

Perceptual perceptual(const Colour& c) { return {c.rgb[0] / 255.0, c.rgb[1] / 255.0, c.rgb[2] / 255.0}; }

Perceptual lerp(const Perceptual& a, const Perceptual& b, double u) {
  if (u >= 1.0) return b;  // exact: a steady step never keeps a trace of the previous colour
  if (u <= 0.0) return a;
  return {a[0] + (b[0] - a[0]) * u, a[1] + (b[1] - a[1]) * u, a[2] + (b[2] - a[2]) * u};
}

Perceptual scaled(const Perceptual& p, double f) { return {p[0] * f, p[1] * f, p[2] * f}; }

double ms(ClockTime t) { return std::chrono::duration<double, std::milli>(t).count(); }

/// Where a program is at `t` after its origin.
struct ProgramPoint {
  int step = 0;
  Perceptual colour{};          // now
  std::uint64_t segment = 0;    // a new value at every transition start
  Perceptual segment_target{};  // where the current transition goes
  Millis segment_left{0};       // how long it still runs
};

ProgramPoint program_at(const Program& p, ClockTime since_origin) {
  ProgramPoint pt;
  const long long period = p.period().count();
  const double t = std::max(0.0, ms(since_origin));
  const auto whole = static_cast<long long>(t);
  const long long cycle = whole / period;
  double within = t - static_cast<double>(cycle * period);
  std::size_t i = 0;
  while (i + 1 < p.steps.size() && within >= static_cast<double>(p.steps[i].dwell.count())) {
    within -= static_cast<double>(p.steps[i].dwell.count());
    ++i;
  }
  const Step& s = p.steps[i];
  const Perceptual to = perceptual(s.colour);
  const Perceptual from = perceptual(p.steps[(i + p.steps.size() - 1) % p.steps.size()].colour);
  const bool first = cycle == 0 && i == 0;  // the defined start scene: shown at once
  const auto base = (static_cast<std::uint64_t>(cycle) * p.steps.size() + i) * 3 + 1;
  const double fade = static_cast<double>(s.fade.count());
  const double dark = static_cast<double>(s.dark.count());
  const auto left = [](double len, double at) {
    return Millis{static_cast<long long>(std::ceil(std::max(0.0, len - at)))};
  };
  pt.step = static_cast<int>(i);
  pt.segment_target = to;
  pt.segment = base + 2;
  if (first) {
    pt.colour = to;
  } else if (s.transition == Transition::crossfade) {
    pt.colour = fade > 0 ? lerp(from, to, within / fade) : to;
    pt.segment_left = left(fade, within);
  } else if (within < fade + dark) {
    pt.colour = fade > 0 ? lerp(from, Perceptual{}, within / fade) : Perceptual{};
    pt.segment = base;
    pt.segment_target = {};
    pt.segment_left = left(fade, within);
  } else {
    pt.colour = fade > 0 ? lerp(Perceptual{}, to, (within - fade - dark) / fade) : to;
    pt.segment_left = left(fade, within - fade - dark);
  }
  return pt;
}

bool is_open(const Schedule& s, const LocalTime& t) {
  for (const Date& d : s.closed_dates)
    if (d.year == t.year && d.month == t.month && d.day == t.day) return false;
  const auto day = static_cast<std::size_t>(std::clamp(t.weekday, 0, 6));
  for (const Interval& iv : s.week[day])
    if (t.seconds_of_day >= iv.open_s && t.seconds_of_day < iv.close_s) return true;
  return false;
}

/// The perceptual factor of a dimmed drive level (dim_level is a fraction of the light).
double dim_factor(const Schedule& s) { return std::pow(std::clamp(s.dim_level, 0.0, 1.0), 1.0 / kFadeGamma); }

Colour scaled_colour(const Colour& c, double f) {
  Colour out = c;
  for (std::size_t i = 0; i < 3; ++i) out.rgb[i] = static_cast<int>(std::lround(c.rgb[i] * f));
  return out;
}

/// The station's program; a hand-built show naming no (or an empty) program gets "off".
const Program& program_of(const ShowConfig& show, const StationConfig& st) {
  static const Program kOff{"off", {Step{Colour{}, Millis{1000}, Millis{0}, Millis{0}, Transition::crossfade, 0}}, 0};
  const auto it = show.programs.find(st.program);
  return it == show.programs.end() || it->second.steps.empty() || it->second.period().count() <= 0 ? kOff : it->second;
}

}  // namespace

const char* to_string(Source s) {
  switch (s) {
    case Source::schedule: return "schedule";
    case Source::show: return "show";
    case Source::trigger: return "trigger";
    case Source::operator_: return "operator";
  }
  return "show";
}

Engine::Engine(ShowConfig show, std::vector<std::vector<bool>> device_fade, Now start)
    : device_fade_{std::move(device_fade)}, show_{std::move(show)} {
  reset_state(start);
}

void Engine::reset_state(Now now) {
  state_.assign(show_.stations.size(), StationState{});
  for (std::size_t i = 0; i < state_.size(); ++i) {
    state_[i].origin = now.mono;
    state_[i].open = is_open(show_.stations[i].schedule, now.local);
  }
}

std::vector<StationFrame> Engine::frame(Now now) {
  std::vector<StationFrame> frames;
  frames.reserve(state_.size());
  for (std::size_t i = 0; i < state_.size(); ++i) {
    const StationConfig& cfg = show_.stations[i];
    const Program& program = program_of(show_, cfg);
    StationState& st = state_[i];
    const bool open = is_open(cfg.schedule, now.local);
    if (open && !st.open) st.origin = now.mono;  // a show starts at its defined scene when it opens
    st.open = open;
    ClockTime event = now.mono;  // when the change (if any) happened: its fade starts there
    for (auto* hold : {&st.trigger, &st.operator_})
      if (*hold && (*hold)->until && *(*hold)->until <= now.mono) {
        event = *(*hold)->until;
        hold->reset();
      }
    if (st.cycled_at) event = std::min(now.mono, *std::exchange(st.cycled_at, std::nullopt));

    const ProgramPoint pt = program_at(program, now.mono - st.origin);
    std::uint64_t key = 0;
    Perceptual target{};
    Perceptual segment_target{};
    bool program_moves = false;  // the program's own transitions reach the device
    Millis blend_len = show_.override_fade;
    if (safe_since_) {
      key = kSafeKey;
      target = segment_target = perceptual(show_.safe_state);
      event = std::min(now.mono, *safe_since_);
      blend_len = show_.safe_fade;
    } else if (const auto& hold = st.operator_ ? st.operator_ : st.trigger) {
      key = hold->id;
      target = segment_target = perceptual(hold->colour);
      if (key != st.layer_key) event = std::min(now.mono, hold->since);
    } else if (open) {
      key = kShowKey;
      target = pt.colour;
      segment_target = pt.segment_target;
      program_moves = true;
    } else {
      key = kClosedKey;
      const double f = cfg.schedule.closed == ClosedMode::dim ? dim_factor(cfg.schedule) : 0.0;
      target = scaled(pt.colour, f);
      segment_target = scaled(pt.segment_target, f);
      program_moves = f > 0;
    }

    bool announce = false;
    Millis announce_fade{0};
    if (!st.started) {
      st.started = true;
      st.layer_key = key;
      st.shown = target;
      st.blend_len = Millis{0};
      st.segment_key = pt.segment;
      st.device_target = drive_of(segment_target);
      announce = true;
    } else if (key != st.layer_key) {
      st.layer_key = key;
      st.blend_from = st.shown;
      st.blend_start = std::max(event, st.blend_start);
      st.blend_len = blend_len;
      st.segment_key = pt.segment;
      st.device_target = drive_of(segment_target);
      announce = true;
      announce_fade = blend_len;
    } else if (program_moves && pt.segment != st.segment_key) {
      st.segment_key = pt.segment;
      st.device_target = drive_of(segment_target);
      announce = true;
      announce_fade = pt.segment_left;
    }

    Perceptual out = target;
    if (st.blend_len.count() > 0 && now.mono < st.blend_start + st.blend_len)
      out = lerp(st.blend_from, target, ms(now.mono - st.blend_start) / static_cast<double>(st.blend_len.count()));
    st.shown = out;

    StationFrame f;
    f.station = i;
    const fw::Rgbw16 drive = drive_of(out);
    for (std::size_t l = 0; l < cfg.lights.size(); ++l) {
      const bool device = i < device_fade_.size() && l < device_fade_[i].size() && device_fade_[i][l];
      if (!device)
        f.lights.push_back({drive, Millis{0}});
      else
        f.lights.push_back({st.device_target, announce ? announce_fade : Millis{0}});
    }
    frames.push_back(std::move(f));
  }
  return frames;
}

std::vector<StationView> Engine::view(Now now) const {
  std::vector<StationView> views;
  for (std::size_t i = 0; i < state_.size(); ++i) {
    const StationConfig& cfg = show_.stations[i];
    const Program& program = program_of(show_, cfg);
    const StationState& st = state_[i];
    StationView v;
    v.name = cfg.name;
    v.program = cfg.program;
    v.steps = static_cast<int>(program.steps.size());
    v.open = is_open(cfg.schedule, now.local);
    const ProgramPoint pt = program_at(program, now.mono - st.origin);
    v.step = pt.step;
    const auto live = [&](const std::optional<Hold>& h) { return h && (!h->until || *h->until > now.mono); };
    Colour shown;
    if (safe_since_) {
      v.source = Source::operator_;
      shown = show_.safe_state;
    } else if (live(st.operator_) || live(st.trigger)) {
      const Hold& h = live(st.operator_) ? *st.operator_ : *st.trigger;
      v.source = live(st.operator_) ? Source::operator_ : Source::trigger;
      shown = h.colour;
      if (h.until) v.hold_left_s = seconds(*h.until - now.mono);
    } else if (v.open) {
      v.source = Source::show;
      shown = program.steps[static_cast<std::size_t>(pt.step)].colour;
    } else {
      v.source = Source::schedule;
      if (cfg.schedule.closed == ClosedMode::dim) {
        shown = scaled_colour(program.steps[static_cast<std::size_t>(pt.step)].colour, dim_factor(cfg.schedule));
      } else {
        v.step = -1;
      }
    }
    v.light = shown.light;
    v.rgb = shown.rgb;
    v.reveals = cfg.reveal_of(shown);
    views.push_back(std::move(v));
  }
  return views;
}

Status Engine::reveal(std::string_view station, const RevealRequest& r, Source source, Now now) {
  std::size_t index = state_.size();
  for (std::size_t i = 0; i < show_.stations.size(); ++i)
    if (show_.stations[i].name == station) index = i;
  if (index == state_.size()) return fail(ErrorKind::not_found, fmt::format("unknown station \"{}\"", station));
  const StationConfig& cfg = show_.stations[index];
  const auto bad = [](std::string m) { return fail(ErrorKind::invalid_input, std::move(m)); };
  if (source != Source::trigger && source != Source::operator_)
    return bad(fmt::format("a reveal comes from a trigger or an operator, not from \"{}\"", to_string(source)));
  const int given = int{r.light.has_value()} + int{r.rgb.has_value()} + int{r.structure.has_value()};
  if (given != 1) return bad("give exactly one of light, rgb or structure");
  Hold hold;
  if (r.light) {
    auto c = named_colour(*r.light);
    if (!c) return bad(fmt::format("unknown light \"{}\" ({})", *r.light, light_names()));
    hold.colour = *c;
  } else if (r.rgb) {
    for (int v : *r.rgb)
      if (v < 0 || v > 255) return bad(fmt::format("rgb value {} is out of range 0..255", v));
    hold.colour = Colour{"rgb", *r.rgb};
  } else {
    std::set<std::string> structures;
    for (const auto& [light, structure] : cfg.reveals) {
      structures.insert(structure);
      if (structure == *r.structure) hold.colour = *named_colour(light);
    }
    std::string known;
    for (const std::string& name : structures) known += (known.empty() ? "" : ", ") + name;
    if (hold.colour.light == "off") {
      if (cfg.reveals.empty())
        return bad(fmt::format("station \"{}\" has no print report, so no structure \"{}\"", cfg.name, *r.structure));
      return bad(fmt::format("station \"{}\" has no structure \"{}\" ({})", cfg.name, *r.structure, known));
    }
    hold.structure = *r.structure;
  }
  const Millis length = r.hold.value_or(show_.default_hold);
  if (length.count() < 1 || length > show_.max_hold)
    return bad(
        fmt::format("hold {} ms is out of range: must be between 1 and {} ms", length.count(), show_.max_hold.count()));
  hold.since = now.mono;
  hold.until = now.mono + length;
  StationState& st = state_[index];
  std::optional<Hold>& slot = source == Source::operator_ ? st.operator_ : st.trigger;
  // The same colour again only extends the hold: no fade restarts, no flicker from repeated presses.
  if (slot && !slot->blackout && slot->colour == hold.colour) {
    hold.id = slot->id;
    hold.since = slot->since;
    slot = hold;
    return ok();
  }
  std::erase_if(st.recent_changes,
                [&](ClockTime t) { return t + std::chrono::seconds{1} <= now.mono || t > now.mono; });
  if (st.recent_changes.size() >= 3)
    return bad(
        fmt::format("station \"{}\" changed its light 3 times in the last second (at most 3 flashes per "
                    "second, WCAG 2.3.1): ask again in a moment",
                    cfg.name));
  st.recent_changes.push_back(now.mono);
  hold.id = next_id_++ + kFirstHoldId;
  slot = hold;
  return ok();
}

Status Engine::cycle(std::string_view station, Now now) {
  for (std::size_t i = 0; i < show_.stations.size(); ++i)
    if (show_.stations[i].name == station) {
      state_[i].cycled_at = now.mono;
      state_[i].trigger.reset();
      state_[i].operator_.reset();
      return ok();
    }
  return fail(ErrorKind::not_found, fmt::format("unknown station \"{}\"", station));
}

void Engine::blackout(Now now) {
  for (StationState& st : state_) {
    if (st.operator_ && st.operator_->blackout) continue;
    Hold h;
    h.blackout = true;
    h.since = now.mono;
    h.id = next_id_++ + kFirstHoldId;
    st.operator_ = h;
  }
}

bool Engine::blacked_out() const {
  return !state_.empty() && std::all_of(state_.begin(), state_.end(),
                                        [](const StationState& st) { return st.operator_ && st.operator_->blackout; });
}

void Engine::button(std::size_t station, Now now) {
  if (station >= show_.stations.size() || !show_.stations[station].button) return;
  const ButtonConfig& b = *show_.stations[station].button;
  RevealRequest r;
  r.rgb = b.reveals.rgb;
  r.hold = b.hold;
  if (reveal(show_.stations[station].name, r, Source::trigger, now)) {
    state_[station].trigger->colour = b.reveals;  // keep its name ("blue"), not "rgb"
    state_[station].trigger->structure = b.structure;
  }
}

void Engine::replace(ShowConfig show, std::vector<std::vector<bool>> device_fade, Now now) {
  std::vector<std::pair<std::string, StationState>> old;
  for (std::size_t i = 0; i < state_.size(); ++i) old.emplace_back(show_.stations[i].name, state_[i]);
  show_ = std::move(show);
  device_fade_ = std::move(device_fade);
  reset_state(now);
  for (std::size_t i = 0; i < state_.size(); ++i)
    for (const auto& [name, st] : old)
      if (name == show_.stations[i].name && st.started) {
        state_[i].started = true;
        state_[i].shown = st.shown;
        state_[i].layer_key = 0;  // a new layer: fade from what is shown into the new first scene
        if (st.operator_ && st.operator_->blackout) state_[i].operator_ = st.operator_;
      }
}

void Engine::begin_safe_state(Now now) {
  if (!safe_since_) safe_since_ = now.mono;
}

bool Engine::safe_state_reached(Now now) const { return safe_since_ && now.mono >= *safe_since_ + show_.safe_fade; }

}  // namespace ae::show
