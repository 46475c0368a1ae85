// SPDX-License-Identifier: GPL-2.0-or-later
// A reader for tar archives held in memory (POSIX ustar, with GNU long names and pax path
// records), enough for InVesalius .inv3 projects. Regular files only; the entries point into
// the caller's buffer.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "firmware_iface/core/result.h"

namespace ae::volume {

struct TarEntry {
  std::string name;       // full path inside the archive ("tmpocjcea/main.plist")
  std::string_view data;  // the member's bytes, a view into the archive buffer
};

/// List the regular files of an uncompressed tar archive.
/// @param[in] tar  the archive bytes (512-byte blocks); must outlive the returned views
/// @return the regular-file entries in archive order, or an error without file context
///         ("header at byte 1024: bad checksum", "member "a/b.dat": truncated: needs 4096 bytes,
///         1000 left"); callers prepend the file
[[nodiscard]] Result<std::vector<TarEntry>> read_tar(std::string_view tar);

/// The entry whose name is `name`, or nullptr.
[[nodiscard]] const TarEntry* find_entry(const std::vector<TarEntry>& entries, std::string_view name);

}  // namespace ae::volume
