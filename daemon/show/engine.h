// SPDX-License-Identifier: GPL-2.0-or-later
// The show engine: a pure function of monotonic time and inputs (schedule, visitor triggers,
// operator commands) to one frame per station and light. No I/O, no clock reads: every call is
// given a Now. One arbiter per station (its lights show the same thing) with priorities
// schedule < show < trigger < operator; holds expire back to the cycle. Changes between sources
// fade over the show's override_fade; steps fade on the perceptual curve (fade_curve.h).
// Lights whose devices fade themselves get one LightOutput with device_fade at each transition
// start and then the target held.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "daemon/show/show_file.h"
#include "daemon/show/time.h"
#include "firmware_iface/colour.h"

namespace ae::show {

/// What a station is asked to show, per light, at one frame.
struct LightOutput {
  fw::Rgbw16 colour;
  Millis device_fade{0};  // > 0 only at a transition start, on lights whose device fades itself
  friend bool operator==(const LightOutput&, const LightOutput&) = default;
};
/// Whether a light's Writer should get `next` after `previous`: when its colour changed or it
/// starts a device fade. A held target (same colour, device_fade 0) must not be submitted again:
/// the Writer would write it at once and cut the device's own fade short.
[[nodiscard]] inline bool should_submit(const LightOutput& previous, const LightOutput& next) {
  return next.device_fade.count() > 0 || next.colour != previous.colour;
}

struct StationFrame {
  std::size_t station = 0;
  std::vector<LightOutput> lights;  // in config order
};

/// Arbiter priorities, lowest first.
enum class Source { schedule, show, trigger, operator_ };
[[nodiscard]] const char* to_string(Source s);  // "schedule", "show", "trigger", "operator"

struct RevealRequest {
  std::optional<std::string> light;       // "red"|"green"|"blue"|"white"|"off"
  std::optional<std::array<int, 3>> rgb;  // 0..255 each
  std::optional<std::string> structure;   // looked up in the station's print report
  std::optional<Millis> hold;             // default: the show's default_hold; 1 ms..max_hold
};

struct StationView {
  std::string name, program;
  int step = -1;  // the program's step shown (or underneath a hold); -1 when closed and off
  int steps = 0;
  std::string light;         // "red", "rgb", "off"...
  std::array<int, 3> rgb{};  // 0..255, perceptual (the target, not mid-fade)
  std::string reveals;       // "bones" or ""
  Source source = Source::show;
  bool open = true;  // schedule
  std::optional<double> hold_left_s;
};

class Engine {
 public:
  /// @param[in] show         a validated show
  /// @param[in] device_fade  [station][light]: true where the device runs fades itself
  ///                         (missing entries: false)
  /// @param[in] start        the first frame shows every open station's first step, unfaded
  Engine(ShowConfig show, std::vector<std::vector<bool>> device_fade, Now start);

  /// One StationFrame per station, in config order. Call at frame_hz with a non-decreasing mono.
  [[nodiscard]] std::vector<StationFrame> frame(Now now);
  [[nodiscard]] std::vector<StationView> view(Now now) const;

  /// Show a light, colour or structure on `station` for r.hold (source trigger or operator_).
  /// Unknown station: not_found; bad light, rgb, structure or hold: invalid_input. Asking the
  /// same colour again only extends the hold; a fourth colour change within 1 s on one station
  /// is refused (invalid_input), so no client can strobe a station (WCAG 2.3.1).
  [[nodiscard]] Status reveal(std::string_view station, const RevealRequest& r, Source source, Now now);
  /// Back to the program (drops holds and the blackout on this station).
  [[nodiscard]] Status cycle(std::string_view station, Now now);
  /// Operator: every station off until cycle or reveal.
  void blackout(Now now);
  [[nodiscard]] bool blacked_out() const;
  /// A visitor button on station `station` (index) fired; ignored without a button config.
  void button(std::size_t station, Now now);

  /// Switch to a new show (a reload): stations start at the new show's first scene, fading
  /// from what they show now (matched by name); holds are dropped, a blackout is kept.
  void replace(ShowConfig show, std::vector<std::vector<bool>> device_fade, Now now);

  /// Shutdown: every light fades to the show's safe_state over safe_fade, above every other
  /// source; keep calling frame() until safe_state_reached().
  void begin_safe_state(Now now);
  [[nodiscard]] bool safe_state_reached(Now now) const;

  [[nodiscard]] const ShowConfig& show() const { return show_; }

  struct Hold {
    Colour colour;
    std::string structure;
    ClockTime since{0};              // when it was asked for (its fade starts there)
    std::optional<ClockTime> until;  // none: until cycle (blackout)
    std::uint64_t id = 0;
    bool blackout = false;
  };
  struct StationState {
    ClockTime origin{0};  // the program's t = 0
    bool open = true;
    std::optional<Hold> trigger, operator_;
    std::array<double, 3> shown{};  // perceptual, last frame
    std::array<double, 3> blend_from{};
    ClockTime blend_start{0};
    Millis blend_len{0};
    std::uint64_t layer_key = 0;        // identity of the winning layer at the last frame
    std::uint64_t segment_key = ~0ULL;  // device-fade bookkeeping: the segment last announced
    fw::Rgbw16 device_target;
    std::optional<ClockTime> cycled_at;
    std::vector<ClockTime> recent_changes;  // reveals that changed the colour, within the last second  // cycle() was
                                            // asked: the fade back starts there
    bool started = false;
  };

 private:
  void reset_state(Now now);
  std::vector<std::vector<bool>> device_fade_;
  ShowConfig show_;
  std::vector<StationState> state_;
  std::optional<ClockTime> safe_since_;
  std::uint64_t next_id_ = 1;
};

}  // namespace ae::show
