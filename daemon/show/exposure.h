// SPDX-License-Identifier: GPL-2.0-or-later
// Paper fades with lux-hours: an estimate per station per year from each light's lux at full
// drive, the program's average drive (luminance-weighted, over one cycle, fades included) and
// the opening hours (and the dimmed level outside them).
#pragma once

#include <cstddef>

#include "daemon/show/show_file.h"

namespace ae::show {

/// Average relative luminance (0..1, linear drive, Rec. 709 weights) of one program cycle.
[[nodiscard]] double average_drive(const Program& p);
/// Open hours per year (52.18 weeks, less the closed dates that fall on open days).
[[nodiscard]] double open_hours_per_year(const Schedule& s);
/// lux-hours per year on station `index` (summed over its lights).
[[nodiscard]] double lux_hours_per_year(const ShowConfig& show, std::size_t index);

}  // namespace ae::show
