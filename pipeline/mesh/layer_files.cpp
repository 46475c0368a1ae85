// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/mesh/layer_files.h"

#include <fmt/format.h>

#include <algorithm>

namespace ae::mesh {
namespace {

bool has_wildcard(std::string_view s) { return s.find_first_of("*?[") != std::string_view::npos; }

/// Match one character against the set starting at pattern[i] == '['; sets `end` to the index
/// after ']'. Returns nullopt-like -1 when the set is not terminated (then '[' is literal).
int match_set(std::string_view p, std::size_t i, char c, std::size_t& end) {
  std::size_t j = i + 1;
  bool negate = false;
  if (j < p.size() && (p[j] == '!' || p[j] == '^')) {
    negate = true;
    ++j;
  }
  bool hit = false;
  bool first = true;
  for (; j < p.size(); ++j) {
    if (p[j] == ']' && !first) {
      end = j + 1;
      return hit != negate ? 1 : 0;
    }
    first = false;
    if (j + 2 < p.size() && p[j + 1] == '-' && p[j + 2] != ']') {
      if (c >= p[j] && c <= p[j + 2]) hit = true;
      j += 2;
    } else if (p[j] == c) {
      hit = true;
    }
  }
  return -1;
}

}  // namespace

bool glob_match(std::string_view p, std::string_view s) {
  if (!s.empty() && s[0] == '.' && (p.empty() || p[0] != '.')) return false;
  std::size_t pi = 0, si = 0;
  std::size_t star = std::string_view::npos, star_s = 0;
  while (si < s.size()) {
    if (pi < p.size() && p[pi] == '*') {
      star = pi++;
      star_s = si;
      continue;
    }
    if (pi < p.size()) {
      if (p[pi] == '?') {
        ++pi;
        ++si;
        continue;
      }
      if (p[pi] == '[') {
        std::size_t end = 0;
        const int m = match_set(p, pi, s[si], end);
        if (m == 1) {
          pi = end;
          ++si;
          continue;
        }
        if (m == -1 && s[si] == '[') {  // unterminated set: a literal '['
          ++pi;
          ++si;
          continue;
        }
      } else if (p[pi] == s[si]) {
        ++pi;
        ++si;
        continue;
      }
    }
    if (star == std::string_view::npos) return false;
    pi = star + 1;
    si = ++star_s;
  }
  while (pi < p.size() && p[pi] == '*') ++pi;
  return pi == p.size();
}

Result<std::vector<std::filesystem::path>> expand_layer_files(const std::vector<std::string>& patterns,
                                                              const std::filesystem::path& base_dir) {
  namespace fs = std::filesystem;
  std::vector<fs::path> out;
  for (const std::string& pattern : patterns) {
    if (pattern.empty()) return fail("failed to expand layer files: empty entry");
    const fs::path entry{pattern};
    const fs::path full = (entry.is_absolute() ? entry : base_dir / entry).lexically_normal();
    const std::string name = full.filename().string();
    const fs::path dir = full.parent_path();
    if (has_wildcard(dir.string()) && has_wildcard(entry.parent_path().string()))
      return fail(fmt::format("failed to expand \"{}\": wildcards are only supported in the file name", pattern));
    std::error_code ec;
    if (!has_wildcard(name)) {
      if (!fs::is_regular_file(full, ec))
        return fail(fmt::format("failed to expand \"{}\": no such file \"{}\"", pattern, full.string()));
      out.push_back(full);
      continue;
    }
    if (!fs::is_directory(dir, ec))
      return fail(fmt::format("failed to expand \"{}\": no such folder \"{}\"", pattern, dir.string()));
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
    if (matched == 0) return fail(fmt::format("failed to expand \"{}\": no file matches in \"{}\"", pattern, dir.string()));
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace ae::mesh
