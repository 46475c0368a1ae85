// SPDX-License-Identifier: GPL-2.0-or-later
// TEMPORARY: the two ae_show types the API needs, declared as the issue 8 contract gives them
// until the "show" branch (daemon/show/show_file.h, engine.h) lands; then this file goes and
// its includers include the real headers.
#pragma once

#include <array>
#include <chrono>
#include <filesystem>
#include <optional>
#include <string>

namespace ae::show {

struct ApiConfig {
  std::string listen = "127.0.0.1:8470";
  std::optional<std::filesystem::path> token_file;
};

struct RevealRequest {
  std::optional<std::string> light;         // "red"|"green"|"blue"|"white"|"off"
  std::optional<std::array<int, 3>> rgb;    // 0..255 each
  std::optional<std::string> structure;     // looked up in the station's print report
  std::optional<std::chrono::milliseconds> hold;
};

}  // namespace ae::show
