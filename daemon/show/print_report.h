// SPDX-License-Identifier: GPL-2.0-or-later
// Which structure each light reveals, read from a print or papercraft folder's report.json
// (written by `edutainer print2d`; format "anatomical-edutainer-report/1"). A layer printed in
// cyan is dark under red, magenta under green, yellow under blue. Read with nlohmann-json here,
// never by linking the pipeline.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <string_view>

#include "firmware_iface/core/result.h"

namespace ae::show {

/// light ("red") -> structure ("bones"). Bad JSON or a layer without name/ink is invalid_input
/// naming `source`.
[[nodiscard]] Result<std::map<std::string, std::string>> parse_print_report(std::string_view json,
                                                                            const std::string& source);
/// The same from FOLDER/report.json (missing: not_found; a folder or FIFO: invalid_input).
[[nodiscard]] Result<std::map<std::string, std::string>> read_print_report(const std::filesystem::path& folder);

}  // namespace ae::show
