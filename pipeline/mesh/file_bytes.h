// SPDX-License-Identifier: GPL-2.0-or-later
// Whole-file reads for the parsers: one read into memory, then pointer parsing.
#pragma once

#include <filesystem>
#include <string>

#include "firmware_iface/core/result.h"

namespace ae::mesh {

/// Read a whole file into memory.
/// @param[in] file  path of a regular file
/// @return its bytes, or an error naming the file ("failed to open ...", "failed to read ...")
[[nodiscard]] Result<std::string> read_file_bytes(const std::filesystem::path& file);

}  // namespace ae::mesh
