// SPDX-License-Identifier: GPL-2.0-or-later
// What a light really did, read back from its JSON-lines light log (`edutainer-sim --log`: one line
// `{"t": s, "r": .., "g": .., "b": .., "w": ..}` per change, rate-limited while fading), and cut
// into the steady steps a print is judged under.
//
// Why here (pipeline/app) and not in sim/: edutainer must not link the simulator, and the log is
// a file format, not a device: the simulator writes it (sim/devices/light_log.h), the verifier
// reads it. optics knows images and spectra only (no files, no time), so the reader sits with the
// other readers of verify's inputs. Both functions are pure; read_light_log is the one file access.
#pragma once

#include <array>
#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "firmware_iface/core/result.h"

namespace ae::app {

/// Emitted light per channel, linear in power, 0 = off, 1 = the channel at full drive (the
/// simulator's LightState scale: after the device's own response curve).
struct LightLevels {
  double r = 0, g = 0, b = 0, w = 0;
  friend bool operator==(const LightLevels&, const LightLevels&) = default;
};

/// Largest per-channel difference.
[[nodiscard]] double max_difference(const LightLevels& a, const LightLevels& b);

struct LightLogLine {
  double t = 0;  ///< seconds since the log's epoch
  LightLevels light;
  int line = 0;  ///< 1-based line number in the file
};

struct LightLog {
  std::string where;  ///< what errors call the log (its file name)
  std::vector<LightLogLine> lines;
  /// The lamp the log says it records (an optional "device" or "map" string on the lines: a device
  /// family or a Modbus map, as --lamp takes it); empty when the log does not say.
  std::string device;
};

/// The largest time a log may hold: 10 years of seconds (edutainer-sim runs at most a year).
inline constexpr double kMaxLogSeconds = 10.0 * 366 * 24 * 3600;

/// Parse a light log. Blank lines are skipped. Every other line must be a JSON object with a
/// number "t" (finite, 0..kMaxLogSeconds, never smaller than the line before), numbers "r", "g",
/// "b" and optionally "w" (default 0), each finite in [0, 1], and optionally "device" or "map" (a
/// non-empty string, the same on every line that has one); other keys are ignored. A log with no
/// line at all is an error (it recorded nothing).
/// @param[in] where  the file name for messages
/// @return the lines, or an invalid_input error "WHERE:LINE: what" (the first bad line)
[[nodiscard]] Result<LightLog> parse_light_log(std::string_view text, const std::string& where);

/// Read and parse a log file (common/files: a folder, a FIFO or a device is refused unopened).
[[nodiscard]] Result<LightLog> read_light_log(const std::filesystem::path& file);

/// How a log is cut into steps.
struct StepOptions {
  /// A step's lines stay within this of its first line on every channel (the log's values have 6
  /// decimals; a fade moves far more than this between two lines).
  double tolerance = 0.01;
  /// A run whose steady time (SteadyStep::seconds) is shorter than this is part of a fade, not a
  /// step (seconds).
  double min_seconds = 0.5;
};

/// invalid_input unless tolerance is finite in [0, 1) and min_seconds finite in (0, kMaxLogSeconds].
[[nodiscard]] Status check_step_options(const StepOptions& options);

/// One steady step: a run of lines within the tolerance that lasted at least min_seconds.
struct SteadyStep {
  /// The colour held longest within the run: what the step showed.
  LightLevels light;
  /// Steady time: from the first line at `light` to the first line after the last one at it (the
  /// log's last t when there is none). A fade's last samples before and the next fade's first
  /// samples after may lie within the tolerance: they belong to the run, not to the steady time.
  double start = 0;
  double end = 0;
  int first_line = 0, last_line = 0;  ///< the log lines of the whole run
  /// The largest level per channel over the steady time, so a brief leak inside it is seen.
  LightLevels peak;
  [[nodiscard]] double seconds() const { return end - start; }
};

/// Cut a parsed log into steady steps (pure). Runs shorter than min_seconds are dropped: they are
/// the fades between steps, which are not judged. A log whose last line is a change has its last
/// state lasting 0 s (nothing after it says how long it held).
[[nodiscard]] Result<std::vector<SteadyStep>> steady_steps(const LightLog& log, const StepOptions& options);

/// What a colour is called: "off" (every channel exactly 0); "red", "green" or "blue" when that
/// channel is the largest and every other (w included) is at most half of it; "white" when r, g and
/// b are each at least 0.8 of the largest or w is the largest; else "rgb" (a mix).
[[nodiscard]] std::string light_name(const LightLevels& light);

/// "r 1.000 g 0.000 b 0.000 w 0.000", for messages.
[[nodiscard]] std::string describe(const LightLevels& light);

}  // namespace ae::app
