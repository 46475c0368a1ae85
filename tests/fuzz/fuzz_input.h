// SPDX-License-Identifier: GPL-2.0-or-later
// What every fuzz target shares: the input type, the invariant check, a text view of the bytes.
// A target is `void NAME(ae::fuzz::Input)` in namespace ae::fuzz; it must never crash, hang or
// trip a sanitizer, and traps (which libFuzzer reports) when an invariant of an accepted input fails.
#pragma once

#include <cstdint>
#include <span>
#include <string_view>

namespace ae::fuzz {

using Input = std::span<const std::uint8_t>;

/// Trap when an invariant does not hold.
inline void require(bool condition) {
  if (!condition) __builtin_trap();
}

/// The fuzz input seen as text.
inline std::string_view as_text(Input in) {
  return {reinterpret_cast<const char*>(in.data()), in.size()};  // NOLINT: fuzz input viewed as text
}

}  // namespace ae::fuzz
