// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/mesh/layer_files.h"

#include <fmt/format.h>

#include <fnmatch.h>

#include <algorithm>

#include "common/files/read_file.h"

namespace ae::mesh {
namespace {

bool has_wildcard(std::string_view s) { return s.find_first_of("*?[") != std::string_view::npos; }

}  // namespace

bool glob_match(std::string_view pattern, std::string_view name) {
  // FNM_PERIOD: a leading '.' only matches a literal '.', as in the shell.
  return ::fnmatch(std::string(pattern).c_str(), std::string(name).c_str(), FNM_PERIOD) == 0;
}

Result<std::vector<std::filesystem::path>> expand_layer_files(const std::vector<std::string>& patterns,
                                                              const std::filesystem::path& base_dir) {
  namespace fs = std::filesystem;
  std::vector<fs::path> out;
  for (const std::string& pattern : patterns) {
    if (pattern.empty()) return fail(ErrorKind::invalid_input, "failed to expand layer files: empty entry");
    const fs::path entry{pattern};
    const fs::path full = (entry.is_absolute() ? entry : base_dir / entry).lexically_normal();
    const std::string name = full.filename().string();
    // A recipe in the working folder has an empty base: its files' folder is ".", not "".
    const fs::path dir = full.has_parent_path() ? full.parent_path() : fs::path{"."};
    if (has_wildcard(dir.string()) && has_wildcard(entry.parent_path().string()))
      return fail(fmt::format("failed to expand \"{}\": wildcards are only supported in the file name", pattern));
    std::error_code ec;
    if (!has_wildcard(name)) {
      if (!fs::is_regular_file(full, ec)) {
        const std::string what = files::describe_path(full);
        if (what == "missing")
          return fail(ErrorKind::not_found, fmt::format("failed to expand \"{}\": no such file \"{}\"", pattern, full.string()));
        return fail(ErrorKind::invalid_input,
                    fmt::format("failed to expand \"{}\": \"{}\" is {}, not a regular file", pattern, full.string(), what));
      }
      out.push_back(full);
      continue;
    }
    if (!fs::is_directory(dir, ec))
      return fail(ErrorKind::not_found, fmt::format("failed to expand \"{}\": no such folder \"{}\"", pattern, dir.string()));
    std::size_t matched = 0;
    for (fs::directory_iterator it{dir, ec}, end; !ec && it != end; it.increment(ec)) {
      const std::string candidate = it->path().filename().string();
      if (!glob_match(name, candidate)) continue;
      std::error_code fec;
      if (!fs::is_regular_file(it->path(), fec)) continue;
      out.push_back(it->path().lexically_normal());
      ++matched;
    }
    if (ec) return fail(fmt::format("failed to expand \"{}\": cannot list \"{}\": {}", pattern, dir.string(), ec.message()));
    if (matched == 0) return fail(ErrorKind::not_found, fmt::format("failed to expand \"{}\": no file matches in \"{}\"", pattern, dir.string()));
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace ae::mesh
