// SPDX-License-Identifier: GPL-2.0-or-later
// UTF-8 to WinAnsiEncoding (Windows-1252), the encoding of the PDF base-14 fonts we use for the
// legend. Pure function.
#pragma once

#include <string>
#include <string_view>

namespace ae::print {

/// Convert UTF-8 text to WinAnsi bytes: ASCII and Latin-1 (é, µ, ±, ×) map to themselves, the
/// Windows-1252 extras (€ – — ‘ ’ “ ” • …) to their 0x80..0x9F codes; anything else, malformed
/// UTF-8 and control characters become '?'.
/// @param[in] utf8  text
[[nodiscard]] std::string to_winansi(std::string_view utf8);

}  // namespace ae::print
