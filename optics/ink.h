// SPDX-License-Identifier: GPL-2.0-or-later
// Process inks on white paper. A print is, per pixel, an amount of cyan, magenta and yellow ink
// (black is never used for anatomy). This is the lowest common vocabulary of the pipeline (which
// makes prints) and the optical simulator (which predicts how they look under a light).
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>

namespace ae::optics {

/// An ink a structure is printed in. The three process inks, and the three two-ink mixtures,
/// which need two filters to read (blue = cyan + magenta, red = magenta + yellow, green = cyan + yellow).
enum class Ink { cyan, magenta, yellow, blue, red, green };

/// Which process inks an ink is made of: {cyan, magenta, yellow}, each 0 or 1.
[[nodiscard]] constexpr std::array<float, 3> process_components(Ink ink) {
  switch (ink) {
    case Ink::cyan: return {1, 0, 0};
    case Ink::magenta: return {0, 1, 0};
    case Ink::yellow: return {0, 0, 1};
    case Ink::blue: return {1, 1, 0};
    case Ink::red: return {0, 1, 1};
    case Ink::green: return {1, 0, 1};
  }
  return {0, 0, 0};
}

[[nodiscard]] constexpr bool is_mixed(Ink ink) {
  return ink == Ink::blue || ink == Ink::red || ink == Ink::green;
}

[[nodiscard]] constexpr std::string_view name(Ink ink) {
  switch (ink) {
    case Ink::cyan: return "cyan";
    case Ink::magenta: return "magenta";
    case Ink::yellow: return "yellow";
    case Ink::blue: return "blue";
    case Ink::red: return "red";
    case Ink::green: return "green";
  }
  return "?";
}

[[nodiscard]] inline std::optional<Ink> parse_ink(std::string_view text) {
  for (Ink ink : {Ink::cyan, Ink::magenta, Ink::yellow, Ink::blue, Ink::red, Ink::green})
    if (text == name(ink)) return ink;
  return std::nullopt;
}

/// The light colour that reveals a process ink as dark on light: cyan absorbs red, and so on.
[[nodiscard]] constexpr std::string_view revealing_primary(Ink ink) {
  switch (ink) {
    case Ink::cyan: return "red";
    case Ink::magenta: return "green";
    case Ink::yellow: return "blue";
    default: return "";
  }
}

}  // namespace ae::optics
