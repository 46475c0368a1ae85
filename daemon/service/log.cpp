// SPDX-License-Identifier: GPL-2.0-or-later
#include "daemon/service/log.h"

#include <unistd.h>

namespace ae::daemon {

std::string log_line(Priority priority, std::string_view text) {
  std::string line = "<" + std::to_string(static_cast<int>(priority)) + ">";
  line.reserve(line.size() + text.size() + 1);
  for (const char c : text) line += (c == '\n' || c == '\r') ? ' ' : c;
  line += '\n';
  return line;
}

void log(Priority priority, std::string_view text) {
  const std::string line = log_line(priority, text);
  std::size_t done = 0;
  while (done < line.size()) {
    const ssize_t n = ::write(STDERR_FILENO, line.data() + done, line.size() - done);
    if (n <= 0) return;  // nowhere to log to: the daemon keeps running
    done += static_cast<std::size_t>(n);
  }
}

}  // namespace ae::daemon
