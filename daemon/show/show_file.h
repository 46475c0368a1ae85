// SPDX-License-Identifier: GPL-2.0-or-later
// The show file (TOML, every key in docs/shows.md): stations, their lights, programs of steps,
// opening hours, visitor buttons and the API's address, parsed and validated in one pass. Every
// error names the file, line and key: `show.toml:12:11: station "knee": unknown program "rbg"`.
// Pure except read_show, which also reads each station's print report (report.json).
#pragma once

#include <array>
#include <chrono>
#include <cstddef>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "firmware_iface/core/result.h"

namespace ae::show {

using Millis = std::chrono::milliseconds;

/// Where a light sits: on the print or papercraft (external) or inside the papercraft (internal).
enum class Role { external, internal };
/// How a step is entered: a crossfade from the previous colour, or out -> dark -> in (no yellow
/// or cyan on the way from red to green).
enum class Transition { crossfade, fade_out_in };

/// A colour as a show file says it: a name and its perceptual 0..255 levels.
struct Colour {
  std::string light = "off";  // "red", "green", "blue", "white", "off" or "rgb"
  std::array<int, 3> rgb{};   // perceptual 0..255 (the engine applies the fade curve)
  friend bool operator==(const Colour&, const Colour&) = default;
};
/// The colour a light name stands for; nothing for an unknown name.
[[nodiscard]] std::optional<Colour> named_colour(std::string_view light);
/// The known light names, for messages: "red, green, blue, white, off".
[[nodiscard]] const char* light_names();

struct Step {
  Colour colour;
  Millis dwell{4000};  // the whole step, fades included
  Millis fade{500};    // crossfade: the fade in; fade_out_in: each of out and in
  Millis dark{0};      // fade_out_in: dark time between out and in
  Transition transition = Transition::crossfade;
  int line = 0;  // in the show file, for messages
};

struct Program {
  std::string name;
  std::vector<Step> steps;  // never empty
  int line = 0;
  /// One full cycle (sum of the dwells).
  [[nodiscard]] Millis period() const;
};

/// Opening hours: per weekday (0 = Monday) a list of [open, close) in seconds of the day, and
/// dates closed. No schedule in the file: always open.
struct Interval {
  int open_s = 0;
  int close_s = 86400;
};
struct Date {
  int year = 0, month = 0, day = 0;
  friend auto operator<=>(const Date&, const Date&) = default;
};
enum class ClosedMode { off, dim };
struct Schedule {
  std::array<std::vector<Interval>, 7> week{
      {{{0, 86400}}, {{0, 86400}}, {{0, 86400}}, {{0, 86400}}, {{0, 86400}}, {{0, 86400}}, {{0, 86400}}}};
  std::vector<Date> closed_dates;
  ClosedMode closed = ClosedMode::off;
  double dim_level = 0.1;  // 0..1 of the program's levels while closed and dimmed
  /// Open hours per week (for the exposure estimate).
  [[nodiscard]] double hours_per_week() const;
};

/// A visitor button: the address is owned by controller/devices/button.h (stored, not parsed here).
struct ButtonConfig {
  std::string address;    // "modbus-tcp://HOST:PORT/UNIT?discrete=N" ...
  Colour reveals;         // what a press shows (button_reveals = "blue" or a structure)
  std::string structure;  // the structure it reveals ("" when none is known)
  Millis hold{10000};     // how long (hold_ms)
};

struct ApiConfig {
  std::string listen = "127.0.0.1:8470";
  std::optional<std::filesystem::path> token_file;
  // Where each key is in the show file ("show.toml:2:10: api.listen"), for the errors found only
  // when the API binds or reads the token (at start, or at a reload that moves it); "" in tests.
  std::string listen_at;
  std::string token_at;
};

/// Whether a reload to `next` must move the API (a new address or token file).
[[nodiscard]] inline bool api_moves(const ApiConfig& now, const ApiConfig& next) {
  return now.listen != next.listen || now.token_file != next.token_file;
}

struct LightConfig {
  std::string address;
  Role role = Role::external;
  double lux_at_full = 100.0;  // illuminance on the print at full white drive (exposure estimate)
};

struct StationConfig {
  std::string name;
  std::vector<LightConfig> lights;             // never empty
  std::string program;                         // a key of ShowConfig::programs
  std::optional<std::filesystem::path> print;  // folder with report.json (relative to the show file)
  std::map<std::string, std::string> reveals;  // light ("red") -> structure ("bones"), from the report
  Schedule schedule;                           // the station's or the show's
  std::optional<ButtonConfig> button;
  int line = 0;
  /// The structure a colour reveals ("" when it reveals none or is not a pure R, G or B).
  [[nodiscard]] std::string reveal_of(const Colour& c) const;
};

/// Bounds the parser enforces (also used by the engine and the API for holds).
namespace limits {
inline constexpr Millis max_dwell{24LL * 3600 * 1000};
inline constexpr Millis max_hold{24LL * 3600 * 1000};
inline constexpr int min_frame_hz = 1;
inline constexpr int max_frame_hz = 200;
inline constexpr std::size_t max_steps = 1000;
inline constexpr std::size_t max_stations = 256;
inline constexpr std::size_t max_lights = 64;
inline constexpr double max_lux = 1e6;
}  // namespace limits

struct ShowConfig {
  std::filesystem::path file;
  ApiConfig api;
  std::vector<StationConfig> stations;
  std::map<std::string, Program> programs;
  int frame_hz = 50;
  Millis default_hold{10000};    // reveal without hold_ms
  Millis max_hold{3600 * 1000};  // longest hold a reveal may ask for
  Millis override_fade{300};     // fade into and out of a reveal, blackout, schedule change
  Colour safe_state;             // shown on shutdown (off)
  Millis safe_fade{1000};
  /// The station by name; nullptr when there is none.
  [[nodiscard]] const StationConfig* station(std::string_view name) const;
};

/// Parse and validate a show (print reports are not read: see read_show).
/// @param[in] text  the TOML
/// @param[in] file  the file name for messages and for resolving relative print folders
[[nodiscard]] Result<ShowConfig> parse_show(std::string_view text, const std::filesystem::path& file);
/// Read a show file (common/config's reader: folders, FIFOs, huge files refused) and each
/// station's print report, so every step knows what it reveals.
[[nodiscard]] Result<ShowConfig> read_show(const std::filesystem::path& file);

}  // namespace ae::show
