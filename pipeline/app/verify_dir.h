// SPDX-License-Identifier: GPL-2.0-or-later
// `edutainer verify DIR`: recompute the reveal figures of a print set from its own files
// (print.png, mask-NAME.png, report.json) so that a print can be re-checked, by a person or by
// CI, without re-rendering it.
#pragma once

#include <filesystem>
#include <optional>

#include "firmware_iface/core/result.h"
#include "optics/ink_model.h"
#include "optics/verify.h"

namespace ae::app {

struct VerifyOverrides {
  std::optional<optics::InkModelKind> model;   // default: the report's judged_by
  std::optional<double> min_iou;               // default: the report's threshold
  std::optional<double> max_leak;
};

struct VerifyOutcome {
  optics::InkModelKind model = optics::InkModelKind::ideal;
  optics::Verdict verdict;
};

[[nodiscard]] Result<VerifyOutcome> verify_print_dir(const std::filesystem::path& dir, const VerifyOverrides& overrides);

}  // namespace ae::app
