// SPDX-License-Identifier: GPL-2.0-or-later
// Run one of the project's executables as a user would, capturing its output and exit status.
#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace ae::test {

struct CommandResult {
  int exit_code = -1;  // -1 when killed by a signal: so a test expecting failure checks for > 0
  std::string output;  // stdout and stderr together
};

/// `command` is run by /bin/sh; stderr is merged into the captured output.
inline CommandResult run_command(const std::string& command) {
  CommandResult result;
  std::FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
  if (pipe == nullptr) return result;
  std::array<char, 4096> buffer{};
  while (std::fgets(buffer.data(), int(buffer.size()), pipe) != nullptr) result.output += buffer.data();
  const int status = ::pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

inline std::string quote(const std::string& s) { return "'" + s + "'"; }

}  // namespace ae::test
