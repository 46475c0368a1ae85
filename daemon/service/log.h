// SPDX-License-Identifier: GPL-2.0-or-later
// The daemon's log: one line per event on stderr with a journald priority prefix ("<3>" error,
// "<4>" warning, "<6>" info), which journald turns into the entry's priority and a terminal shows
// as is. Each line goes out in one write(), so lines from several threads never interleave.
#pragma once

#include <string>
#include <string_view>

namespace ae::daemon {

enum class Priority { err = 3, warning = 4, info = 6, debug = 7 };

/// "<3>text\n" (a newline inside `text` becomes a space: one event, one journal entry).
[[nodiscard]] std::string log_line(Priority priority, std::string_view text);

/// Write log_line() to stderr (fd 2) in one write.
void log(Priority priority, std::string_view text);

inline void log_error(std::string_view text) { log(Priority::err, text); }
inline void log_warning(std::string_view text) { log(Priority::warning, text); }
inline void log_info(std::string_view text) { log(Priority::info, text); }

}  // namespace ae::daemon
