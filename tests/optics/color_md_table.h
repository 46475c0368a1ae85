// SPDX-License-Identifier: GPL-2.0-or-later
// The expectations of the optics tests, typed in from docs/reference/color.md §2 ("Crosstalk:
// relative luminance of each patch under each light") — never computed by the code under test.
#pragma once

#include <array>
#include <string_view>

namespace ae::optics::test {

struct ColorMdRow {
  std::string_view what;  // the table's first column
  std::array<double, 7> values;  // C, M, Y, MY, CY, CM, CMY
};

inline constexpr std::array<ColorMdRow, 12> kColorMdTable = {{
    {"Lee 106 Primary Red, D50", {0.042, 0.811, 0.936, 0.758, 0.040, 0.038, 0.037}},
    {"Lee 106 Primary Red, 3200 K", {0.043, 0.826, 0.937, 0.772, 0.041, 0.039, 0.038}},
    {"Wratten 25 red, D50", {0.040, 0.730, 0.937, 0.683, 0.039, 0.035, 0.034}},
    {"red LED 630 nm / 20 nm", {0.038, 0.948, 0.937, 0.886, 0.037, 0.037, 0.036}},
    {"Lee 139 Primary Green, D50", {0.424, 0.058, 0.876, 0.053, 0.362, 0.036, 0.033}},
    {"Lee 139 Primary Green, 3200 K", {0.412, 0.058, 0.886, 0.054, 0.357, 0.035, 0.033}},
    {"Wratten 58 green, D50", {0.376, 0.064, 0.842, 0.057, 0.296, 0.034, 0.031}},
    {"green LED 525 nm / 35 nm", {0.465, 0.057, 0.875, 0.053, 0.399, 0.037, 0.035}},
    {"Lee 119 Dark Blue, D50", {0.611, 0.102, 0.352, 0.039, 0.184, 0.073, 0.028}},
    {"Lee 119 Dark Blue, 3200 K", {0.591, 0.098, 0.406, 0.045, 0.205, 0.066, 0.029}},
    {"Wratten 47 blue, D50", {0.706, 0.154, 0.072, 0.027, 0.057, 0.117, 0.025}},
    {"blue LED 460 nm / 22 nm", {0.736, 0.232, 0.072, 0.031, 0.058, 0.175, 0.028}},
}};

}  // namespace ae::optics::test
