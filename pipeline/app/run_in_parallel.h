// SPDX-License-Identifier: GPL-2.0-or-later
// Run independent jobs on a few threads and report the first failure (in job order).
#pragma once

#include <functional>
#include <vector>

#include "firmware_iface/core/result.h"

namespace ae::app {

/// @param[in] jobs     independent jobs; each must be safe to run beside the others
/// @param[in] threads  how many run at once (at least 1); few, since each may hold a page image
/// @return ok, or the error of the first failing job in the list
[[nodiscard]] Status run_in_parallel(const std::vector<std::function<Status()>>& jobs, unsigned threads);

}  // namespace ae::app
