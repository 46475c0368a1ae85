// SPDX-License-Identifier: GPL-2.0-or-later
// The staff web page served at /: daemon/api/staff/index.html, embedded into the binary at build
// time (staff_page.cpp.in), so the daemon serves it with nothing downloaded and no files installed.
#pragma once

#include <string_view>

namespace ae::daemon {

/// The page's HTML (one self-contained document: its CSS and script inline).
[[nodiscard]] std::string_view staff_page();

}  // namespace ae::daemon
