// SPDX-License-Identifier: GPL-2.0-or-later
// Who may reach the API: the [api] listen address ("HOST:PORT", "[::1]:8470") and the bearer
// token file that any address other than loopback requires.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "firmware_iface/core/result.h"

namespace ae::daemon {

struct ListenAddress {
  std::string host;  // "127.0.0.1", "0.0.0.0", "::1" (without brackets)
  int port = 0;      // 0-65535; 0 = any free port (tests)
};

/// "HOST:PORT" or "[IPV6]:PORT" as an address; invalid_input naming what is wrong.
[[nodiscard]] Result<ListenAddress> parse_listen(std::string_view text);

/// 127.0.0.0/8, ::1 and "localhost": only this machine can connect.
[[nodiscard]] bool is_loopback(std::string_view host);

/// The largest token file read (a token is one line; anything bigger is not a token file).
inline constexpr std::uintmax_t kMaxTokenFileBytes = 4096;

/// The bearer token from its file: the file's text without surrounding whitespace.
/// Refused (with the path and the reason) when the file is missing, not a regular file, empty
/// or whitespace only, readable by others (mode o+r: chmod 600 or 640), or over 4 kB.
[[nodiscard]] Result<std::string> read_token_file(const std::filesystem::path& file);

/// The token the API requires: read from `token_file` when one is configured (on any address),
/// none on loopback without one, and an error for any other address without one.
[[nodiscard]] Result<std::optional<std::string>> required_token(const ListenAddress& listen,
                                                                const std::optional<std::filesystem::path>& token_file);

}  // namespace ae::daemon
