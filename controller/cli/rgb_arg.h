// SPDX-License-Identifier: GPL-2.0-or-later
// The "R,G,B" value of edutainerctl's --rgb flags (set, encode, reveal): one parser, so every
// subcommand takes and refuses the same texts.
#pragma once

#include <array>
#include <charconv>
#include <string_view>

#include "firmware_iface/core/result.h"

namespace ae::controller::cli {

/// Three whole numbers 0-255 separated by commas. The error (ErrorKind::invalid_input) says what
/// is wrong without naming the flag: "expected R,G,B with each 0-255", "expected three values R,G,B".
[[nodiscard]] inline Result<std::array<int, 3>> parse_rgb_arg(std::string_view text) {
  std::array<int, 3> rgb{};
  std::size_t count = 0;
  while (true) {
    const auto comma = text.find(',');
    const std::string_view part = text.substr(0, comma);
    int x = -1;
    const auto [end, ec] = std::from_chars(part.data(), part.data() + part.size(), x);
    if (ec != std::errc{} || end != part.data() + part.size() || x < 0 || x > 255)
      return fail(ErrorKind::invalid_input, "expected R,G,B with each 0-255");
    if (count < rgb.size()) rgb[count] = x;
    ++count;
    if (comma == std::string_view::npos) break;
    text = text.substr(comma + 1);
  }
  if (count != rgb.size()) return fail(ErrorKind::invalid_input, "expected three values R,G,B");
  return rgb;
}

}  // namespace ae::controller::cli
