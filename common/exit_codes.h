// SPDX-License-Identifier: GPL-2.0-or-later
// The exit codes of every executable (edutainer, edutainerctl, edutainer-sim, edutainerd), so
// scripts and systemd can tell a bad file from a failed run from a failed check.
//
//   0  ok
//   1  the run failed (a device, the disk, the renderer)
//   2  usage or input error (a flag, a recipe, a mesh, a config: fix the input and run again)
//   3  a check failed (verify, print2d --strict: the outputs exist, the verdict is "not revealed")
#pragma once

#include "firmware_iface/core/result.h"

namespace ae {

inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;
inline constexpr int kExitUsage = 2;
inline constexpr int kExitCheckFailed = 3;

/// 2 for what the user can fix in the input (invalid input, not found), 1 for the rest.
[[nodiscard]] constexpr int exit_code_for(ErrorKind kind) {
  return (kind == ErrorKind::invalid_input || kind == ErrorKind::not_found) ? kExitUsage : kExitFailure;
}
[[nodiscard]] inline int exit_code_for(const Error& error) { return exit_code_for(error.kind()); }

}  // namespace ae
