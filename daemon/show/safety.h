// SPDX-License-Identifier: GPL-2.0-or-later
// Photosensitivity (WCAG 2.3.1): a program may not flash more than 3 times in any 1-s window.
// A transition is any change of 10 % or more of a channel's drive (general and red flashes
// alike), fades included (a fade counts when it starts); fade_out_in counts out and in.
#pragma once

#include <string>

#include "daemon/show/show_file.h"

namespace ae::show {

inline constexpr int kMaxTransitionsPerSecond = 3;

/// The most transitions in any 1-s window of the repeating program.
[[nodiscard]] int max_transitions_per_second(const Program& p);
/// Ok, or why the program is refused (invalid_input): "program "strobe" changes 10 times in 1 s
/// (at most 3, WCAG 2.3.1): lengthen dwell_ms".
[[nodiscard]] Status check_flashes(const Program& p);

}  // namespace ae::show
