// SPDX-License-Identifier: GPL-2.0-or-later
#include "sim/devices/blink1_emulator.h"

#include <algorithm>
#include <cmath>

namespace ae::sim {
namespace {

constexpr std::uint8_t kReportId = 0x01;
constexpr ClockTime k10ms = std::chrono::milliseconds{10};

std::string hex2(unsigned v) {
  static constexpr char kDigits[] = "0123456789abcdef";
  return {'0', 'x', kDigits[(v >> 4) & 0xF], kDigits[v & 0xF]};
}

std::uint8_t to8(double level) {
  return static_cast<std::uint8_t>(std::lround(std::clamp(level, 0.0, 1.0) * 255.0));
}

Levels rgb_levels(std::uint8_t r, std::uint8_t g, std::uint8_t b) { return {level8(r), level8(g), level8(b), 0.0}; }

}  // namespace

Blink1Emulator::Blink1Emulator(const Clock& clock, Blink1Options options)
    : clock_{clock}, options_{std::move(options)} {
  replug();
}

void Blink1Emulator::replug() {
  plug_.replug();
  leds_.assign(static_cast<std::size_t>(std::max(1, options_.leds)), Fade{});
  pattern_.assign(options_.pattern_slots, PatternLine{});  // dark pattern: the safe state
  play_.reset();
  watchdog_.reset();
  last_fade_10ms_ = 0;
  pattern_led_ = 0;
  reply_.assign(kReportSize, 0);
  reply_[0] = kReportId;
}

Status Blink1Emulator::send_output(std::span<const std::uint8_t> report) {
  AE_TRY(plug_.check(name(), "send output report"), "hid output report");
  return fail("failed to handle output report of " + std::to_string(report.size()) + " bytes on " + name() +
              ": blink(1) takes feature reports only (devices.md §2)");
}

Result<Bytes> Blink1Emulator::read_input(std::size_t /*size*/, std::chrono::milliseconds /*timeout*/) {
  AE_TRY(plug_.check(name(), "read input report"), "hid input report");
  return Bytes{};  // blink(1) sends no input reports
}

Status Blink1Emulator::send_feature(std::span<const std::uint8_t> report) {
  AE_TRY(plug_.check(name(), "send feature report"), "hid feature report");
  if (report.size() != kReportSize)
    return fail("failed to parse blink1 feature report: " + std::to_string(report.size()) + " bytes, expected " +
                std::to_string(kReportSize) + " (" + to_hex(report) + ")");
  if (report[0] != kReportId)
    return fail("failed to parse blink1 feature report: report id " + hex2(report[0]) + ", expected 0x01");
  const ClockTime now = clock_.now();
  settle(now);
  return handle(report, now);
}

Result<Bytes> Blink1Emulator::get_feature(std::uint8_t id, std::size_t size) {
  AE_TRY(plug_.check(name(), "get feature report"), "hid feature report");
  if (id != kReportId) return fail("failed to get blink1 feature report " + hex2(id) + ": only report 0x01 exists");
  if (size < kReportSize)
    return fail("failed to get blink1 feature report: buffer of " + std::to_string(size) + " bytes, need 9");
  Bytes out = reply_;
  out.resize(size, 0);
  return out;
}

Status Blink1Emulator::handle(std::span<const std::uint8_t> r, ClockTime now) {
  const std::uint8_t cmd = r[1];
  const auto leds = leds_.size();
  // LED selector n: 0 = all, 1..leds = one LED.
  auto selected = [&](std::uint8_t n) -> Result<std::vector<std::size_t>> {
    if (n > leds) return fail("failed to select blink1 led " + std::to_string(n) + ": device has " + std::to_string(leds));
    std::vector<std::size_t> out;
    for (std::size_t i = 0; i < leds; ++i)
      if (n == 0 || i + 1 == n) out.push_back(i);
    return out;
  };
  reply_.assign(r.begin(), r.end());  // the firmware answers a plain read with the last message

  switch (cmd) {
    case 'c': {  // fade to RGB: 01 63 R G B Th Tl n
      auto sel = selected(r[7]);
      if (!sel) return sel.error().context("blink1 fade");
      stop_play(now);
      last_fade_10ms_ = static_cast<std::uint16_t>((r[5] << 8) | r[6]);
      for (std::size_t i : *sel) leds_[i].start_fade(now, rgb_levels(r[2], r[3], r[4]), last_fade_10ms_ * k10ms);
      return ok();
    }
    case 'n': {  // set RGB now: 01 6E R G B 00 00 n
      auto sel = selected(r[7]);
      if (!sel) return sel.error().context("blink1 set rgb");
      stop_play(now);
      for (std::size_t i : *sel) leds_[i].set(now, rgb_levels(r[2], r[3], r[4]));
      return ok();
    }
    case 'r': {  // read RGB: reply 01 72 R G B Th Tl n
      const std::size_t led = r[7] == 0 ? 0 : std::size_t{r[7]} - 1;
      if (led >= leds) return fail("failed to read blink1 led " + std::to_string(r[7]) + ": no such led");
      const auto rgb = rgb_at(led, now);
      reply_ = {kReportId, 'r', rgb[0], rgb[1], rgb[2], static_cast<std::uint8_t>(last_fade_10ms_ >> 8),
                static_cast<std::uint8_t>(last_fade_10ms_ & 0xFF), r[7], 0};
      return ok();
    }
    case 'p': {  // play / stop: 01 70 on start end count
      if (r[2] == 0) {
        stop_play(now);
        return ok();
      }
      if (r[3] >= pattern_.size() || r[4] >= pattern_.size())
        return fail("failed to play blink1 pattern " + std::to_string(r[3]) + ".." + std::to_string(r[4]) +
                    ": " + std::to_string(pattern_.size()) + " slots");
      stop_play(now);
      Play p;
      p.start = now;
      p.first = r[3];
      p.last = r[4] == 0 ? pattern_.size() - 1 : std::size_t{r[4]};
      p.count = r[5];
      p.start_levels = levels_at(now);
      if (p.last < p.first) return fail("failed to play blink1 pattern: end before start");
      play_ = p;
      return ok();
    }
    case 'S': {  // play state: reply 01 53 playing start end count pos 00
      std::size_t pos = 0;
      bool playing = false;
      if (play_) {
        playing = playing_at(now);
        pos = play_->first;
        // Position: the line being faded at `now`.
        ClockTime cycle{0};
        for (std::size_t i = play_->first; i <= play_->last; ++i) cycle += pattern_[i].time_10ms * k10ms;
        if (cycle > ClockTime{0}) {
          ClockTime off = (now - play_->start) % cycle;
          for (std::size_t i = play_->first; i <= play_->last; ++i) {
            const ClockTime d = pattern_[i].time_10ms * k10ms;
            if (off < d) { pos = i; break; }
            off -= d;
          }
        }
        if (!playing) pos = play_->last;
      }
      reply_ = {kReportId, 'S', static_cast<std::uint8_t>(playing ? 1 : 0),
                static_cast<std::uint8_t>(play_ ? play_->first : 0), static_cast<std::uint8_t>(play_ ? play_->last : 0),
                static_cast<std::uint8_t>(play_ ? play_->count : 0), static_cast<std::uint8_t>(pos), 0, 0};
      return ok();
    }
    case 'P': {  // write pattern line: 01 50 R G B Th Tl pos
      if (r[7] >= pattern_.size()) return fail("failed to write blink1 pattern line " + std::to_string(r[7]) + ": out of range");
      pattern_[r[7]] = PatternLine{r[2], r[3], r[4], static_cast<std::uint16_t>((r[5] << 8) | r[6]), pattern_led_};
      return ok();
    }
    case 'R': {  // read pattern line: reply 01 52 R G B Th Tl pos
      if (r[7] >= pattern_.size()) return fail("failed to read blink1 pattern line " + std::to_string(r[7]) + ": out of range");
      const PatternLine& l = pattern_[r[7]];
      reply_ = {kReportId, 'R', l.r, l.g, l.b, static_cast<std::uint8_t>(l.time_10ms >> 8),
                static_cast<std::uint8_t>(l.time_10ms & 0xFF), r[7], 0};
      return ok();
    }
    case 'W':  // save patterns: the real flash write outlasts the USB timeout, so the host sees an error
      if (!(r[2] == 0xBE && r[3] == 0xEF && r[4] == 0xCA && r[5] == 0xFE))
        return fail("failed to parse blink1 save-patterns report: missing BE EF CA FE magic");
      return fail("failed to send blink1 save-patterns report: timeout (flash write outlasts the usb timeout)");
    case 'D': {  // server tickle: 01 44 on Th Tl st sp ep
      if (r[2] == 0) {
        watchdog_.reset();
        return ok();
      }
      const std::uint16_t t = static_cast<std::uint16_t>((r[3] << 8) | r[4]);
      watchdog_ = Watchdog{now + t * k10ms, r[5] != 0, r[6], r[7]};
      return ok();
    }
    case 'l':  // set LED for the next pattern line (fw >= 204)
      if (r[2] > leds) return fail("failed to set blink1 pattern led " + std::to_string(r[2]) + ": no such led");
      pattern_led_ = r[2];
      return ok();
    case 'v':  // version: reply digits in bytes 3 and 4, version = major * 100 + minor
      reply_ = {kReportId, 'v', 0, static_cast<std::uint8_t>('0' + options_.version / 100),
                static_cast<std::uint8_t>('0' + options_.version % 100 % 10), 0, 0, 0, 0};
      return ok();
    case 'B':  // startup params (mk3): mode start end count
      if (r[2] > 2) return fail("failed to set blink1 startup mode " + std::to_string(r[2]) + ": expected 0..2");
      startup_ = {r[2], r[3], r[4], r[5]};
      return ok();
    case 'b':
      reply_ = {kReportId, 'b', startup_[0], startup_[1], startup_[2], startup_[3], 0, 0, 0};
      return ok();
    case 'G':  // "GoBoot": the device leaves for its bootloader and disappears from the bus
      if (!(r[2] == 'o' && r[3] == 'B' && r[4] == 'o' && r[5] == 'o' && r[6] == 't'))
        return fail("failed to parse blink1 bootloader report: missing \"oBoot\"");
      plug_.unplug();
      return ok();
    default:
      return fail("failed to parse blink1 feature report: unknown command " + hex2(cmd) + " (" + to_hex(r) + ")");
  }
}

void Blink1Emulator::settle(ClockTime now) {
  if (!watchdog_ || now < watchdog_->deadline) return;
  auto p = effective_play(now);
  watchdog_.reset();
  play_ = p;
}

void Blink1Emulator::stop_play(ClockTime now) {
  if (!play_) return;
  const auto levels = play_levels(*play_, now);
  for (std::size_t i = 0; i < leds_.size(); ++i) leds_[i].set(now, levels[i]);
  play_.reset();
}

std::optional<Blink1Emulator::Play> Blink1Emulator::effective_play(ClockTime t) const {
  if (watchdog_ && t >= watchdog_->deadline) {
    Play p;
    p.start = watchdog_->deadline;
    p.first = std::min<std::size_t>(watchdog_->first, pattern_.size() - 1);
    p.last = watchdog_->last == 0 ? pattern_.size() - 1 : std::min<std::size_t>(watchdog_->last, pattern_.size() - 1);
    if (p.last < p.first) p.last = p.first;
    p.count = 0;  // the fallback pattern loops until the host comes back
    if (watchdog_->stay_lit) {
      if (play_ && play_->start <= p.start) {
        p.start_levels = play_levels(*play_, p.start);
      } else {
        for (const Fade& f : leds_) p.start_levels.push_back(f.at(p.start));
      }
    } else {
      p.start_levels.assign(leds_.size(), Levels{});
    }
    return p;
  }
  if (play_ && t >= play_->start) return play_;
  return std::nullopt;
}

std::vector<Levels> Blink1Emulator::play_levels(const Play& p, ClockTime t) const {
  std::vector<Levels> cur = p.start_levels;
  auto apply = [&](const PatternLine& l, double u, std::vector<Levels>& levels) {
    const Levels target = rgb_levels(l.r, l.g, l.b);
    for (std::size_t i = 0; i < levels.size(); ++i) {
      if (l.led != 0 && l.led != i + 1) continue;
      for (std::size_t c = 0; c < 4; ++c) levels[i][c] += (target[c] - levels[i][c]) * u;
    }
  };
  auto run_all = [&](std::vector<Levels>& levels) {
    for (std::size_t i = p.first; i <= p.last; ++i) apply(pattern_[i], 1.0, levels);
  };
  ClockTime cycle{0};
  for (std::size_t i = p.first; i <= p.last; ++i) cycle += pattern_[i].time_10ms * k10ms;
  if (t < p.start) return cur;
  if (cycle == ClockTime{0}) {  // instantaneous lines: the last colours stick
    run_all(cur);
    return cur;
  }
  ClockTime offset = t - p.start;
  if (offset >= cycle) {
    // After the first cycle every loop starts from the end colours of the previous one.
    run_all(cur);
    const auto loops_done = 1 + (offset - cycle) / cycle;
    if (p.count != 0 && loops_done >= p.count) return cur;
    offset = (offset - cycle) % cycle;
  }
  for (std::size_t i = p.first; i <= p.last; ++i) {
    const ClockTime d = pattern_[i].time_10ms * k10ms;
    if (offset < d) {
      apply(pattern_[i], seconds(offset) / seconds(d), cur);
      return cur;
    }
    apply(pattern_[i], 1.0, cur);
    offset -= d;
  }
  return cur;
}

bool Blink1Emulator::playing_at(ClockTime t) const {
  const auto p = effective_play(t);
  if (!p) return false;
  if (p->count == 0) return true;
  ClockTime cycle{0};
  for (std::size_t i = p->first; i <= p->last; ++i) cycle += pattern_[i].time_10ms * k10ms;
  return t - p->start < cycle * p->count;
}

std::vector<Levels> Blink1Emulator::levels_at(ClockTime t) const {
  if (const auto p = effective_play(t)) return play_levels(*p, t);
  std::vector<Levels> out;
  out.reserve(leds_.size());
  for (const Fade& f : leds_) out.push_back(f.at(t));
  return out;
}

std::array<std::uint8_t, 3> Blink1Emulator::rgb_at(std::size_t led, ClockTime t) const {
  const auto levels = levels_at(t);
  const Levels& l = levels.at(led);
  return {to8(l[0]), to8(l[1]), to8(l[2])};
}

LightState Blink1Emulator::light_at(ClockTime t) const {
  if (!plug_.plugged()) return {};
  return mean_light(levels_at(t), options_.response);
}

}  // namespace ae::sim
