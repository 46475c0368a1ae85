// SPDX-License-Identifier: GPL-2.0-or-later
// Pure mapping from an OS error number to the text our transport errors carry, so the messages
// can be tested without hardware (a device that is gone cannot be unplugged in CI).
#pragma once

#include <string>
#include <string_view>

#include "firmware_iface/core/result.h"

namespace ae::controller {

/// "ENODEV" for ENODEV, "errno 1234" for numbers without a name.
[[nodiscard]] std::string errno_name(int err);

/// A short reason for an errno: "device gone (ENODEV)", "permission denied (EACCES)".
[[nodiscard]] std::string errno_reason(int err);

/// What an OS error number means for the link (ErrorKind): device_gone when the device has left
/// (unplugged, reset, powered off: reopen rather than retry), timeout, io for EIO, and failed
/// for the rest (permission, busy, a request the device rejected).
[[nodiscard]] ErrorKind errno_kind(int err);

/// The error of a failed hidapi call, of kind errno_kind(err).
/// @param[in] operation  what we tried, e.g. "send feature report to"
/// @param[in] device     the device's name, e.g. "blink1 2000ab12"
/// @param[in] err        errno right after the call (0 if unknown)
/// @param[in] library_message  hidapi's hid_error() text converted to UTF-8 (may be empty)
/// @return "failed to send feature report to blink1 2000ab12: device gone (ENODEV)"; the library
///         text is appended only when it adds something beyond the errno.
[[nodiscard]] Error hid_io_error(std::string_view operation, std::string_view device, int err,
                                 std::string_view library_message);

}  // namespace ae::controller
