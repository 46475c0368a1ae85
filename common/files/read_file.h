// SPDX-License-Identifier: GPL-2.0-or-later
// The one whole-file reader: every area that reads a user's file into memory calls it, so every
// such error reads the same ("failed to read "FILE": is a folder") and carries an ErrorKind.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

#include "firmware_iface/core/result.h"

namespace ae::files {

/// The largest file read_file accepts unless told otherwise (1 GiB: the Debian head example is
/// 3 MB compressed, the largest meshes seen some 100 MB).
inline constexpr std::uintmax_t default_max_bytes = std::uintmax_t{1} << 30;

/// What a path is, in words for a message: "a regular file", "a folder", "a FIFO", "a socket",
/// "a character device", "a block device", "a symlink loop", "missing", or "unreadable (why)".
/// @param[in] path  any path; symlinks are followed
[[nodiscard]] std::string describe_path(const std::filesystem::path& path);

/// Read a whole regular file into memory.
/// Checks what the path is before opening it (a folder, a FIFO, a device or a symlink loop is
/// named as such and never opened, so a FIFO does not block), and the size against `max_bytes`
/// before allocating.
/// @param[in] file       path of a regular file (symlinks to one are fine)
/// @param[in] max_bytes  refuse larger files
/// @return its bytes, or an error "failed to read "FILE": WHAT" of kind not_found (missing),
///         invalid_input (not a regular file, too large) or io (permission, read error)
[[nodiscard]] Result<std::string> read_file(const std::filesystem::path& file,
                                            std::uintmax_t max_bytes = default_max_bytes);

/// An error about what a file holds (a parser's error), as invalid_input unless it already has
/// a kind, so a malformed file exits like a missing one (2, common/exit_codes.h), not like a crash.
[[nodiscard]] inline Error content_error(const Error& e) {
  return e.kind() == ErrorKind::failed ? Error{ErrorKind::invalid_input, e.message()} : e;
}

}  // namespace ae::files
