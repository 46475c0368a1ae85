// SPDX-License-Identifier: GPL-2.0-or-later
// A strict reader over one TOML table: typed getters with defaults, errors that carry
// "FILE:LINE:COL", and a final check that rejects keys nobody asked for (a typo in a recipe must
// not be silently ignored), with a "did you mean" suggestion.
#pragma once

#include <toml++/toml.h>

#include <array>
#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "firmware_iface/core/result.h"

namespace ae::recipe {

class TomlTableReader {
 public:
  /// @param[in] table   the table to read (must outlive the reader)
  /// @param[in] source  file name for messages
  /// @param[in] path    dotted path of the table ("" for the root, "camera", "layers[2]")
  TomlTableReader(const toml::table& table, std::string source, std::string path);

  [[nodiscard]] Result<std::optional<std::string>> string(const std::string& key);
  [[nodiscard]] Result<std::optional<double>> number(const std::string& key);
  [[nodiscard]] Result<std::optional<std::int64_t>> integer(const std::string& key);
  [[nodiscard]] Result<std::optional<bool>> boolean(const std::string& key);
  /// A string or an array of strings.
  [[nodiscard]] Result<std::optional<std::vector<std::string>>> strings(const std::string& key);
  /// An array of exactly three numbers.
  [[nodiscard]] Result<std::optional<std::array<double, 3>>> vec3(const std::string& key);
  /// A sub-table; nullptr when absent, an error when present but not a table.
  [[nodiscard]] Result<const toml::table*> table(const std::string& key);
  /// An array of tables ([[key]]); empty when absent.
  [[nodiscard]] Result<std::vector<const toml::table*>> tables(const std::string& key);

  /// An error located at `key` (or at the table when the key is absent).
  [[nodiscard]] Error error_at(const std::string& key, const std::string& message) const;
  /// Fails on the first key that no getter asked for.
  [[nodiscard]] Status reject_unknown_keys() const;

  [[nodiscard]] const std::string& source() const { return source_; }
  [[nodiscard]] std::string child_path(const std::string& key) const;

 private:
  const toml::node* get(const std::string& key);
  [[nodiscard]] std::string where(const toml::source_region& region) const;
  [[nodiscard]] std::string qualified(const std::string& key) const;

  const toml::table& table_;
  std::string source_;
  std::string path_;
  std::set<std::string> asked_;
};

/// Levenshtein distance, for "did you mean" suggestions.
[[nodiscard]] std::size_t edit_distance(std::string_view a, std::string_view b);

}  // namespace ae::recipe
