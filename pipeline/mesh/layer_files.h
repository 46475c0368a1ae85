// SPDX-License-Identifier: GPL-2.0-or-later
// Turn the file entries of a layer (paths or globs) into a concrete, sorted file list.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "firmware_iface/core/result.h"

namespace ae::mesh {

/// Shell-style match of one file name (fnmatch(3) with FNM_PERIOD): `*` any run, `?` one
/// character, `[abc]`, `[a-z]`, `[!x]`/`[^x]` sets, `\\` escapes. A leading '.' is only matched
/// by a literal '.' (like the shell).
/// @param[in] pattern  the file-name pattern (no '/')
/// @param[in] name     a file name
[[nodiscard]] bool glob_match(std::string_view pattern, std::string_view name);

/// Expand layer entries to files. Each entry is a path, or a path whose file-name part is a
/// glob (e.g. `Data/*psoas*.vtk`); wildcards in folder parts are not supported. Relative
/// entries are taken from base_dir. Only regular files (or links to them) match.
/// @param[in] patterns  entries as written in the recipe
/// @param[in] base_dir  folder relative entries are resolved against (usually the recipe's)
/// @return the files, sorted and de-duplicated (lexically normalised paths), or an error naming
///         the first entry that matches nothing, e.g.
///         `failed to expand "Data/*psoas*.vtk": no file matches in "/x/Data"`
[[nodiscard]] Result<std::vector<std::filesystem::path>> expand_layer_files(const std::vector<std::string>& patterns,
                                                                            const std::filesystem::path& base_dir);

}  // namespace ae::mesh
