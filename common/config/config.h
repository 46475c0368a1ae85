// SPDX-License-Identifier: GPL-2.0-or-later
// The one config reader (toml++ behind it) for recipes, the device catalogue, Modbus maps and
// DMX fixtures. A `Table` gives typed, strict access to one TOML table:
//   - every getter refuses a wrong type; numbers refuse NaN/inf and values outside [min, max];
//   - finish() refuses keys nobody asked for (a typo must not pass), with "did you mean";
//   - every error has one form, "FILE:LINE:COL: PATH.KEY: what", and ErrorKind::invalid_input
//     (a missing file is ErrorKind::not_found).
// Numbers are parsed by toml++ (locale-free).
#pragma once

#include <toml++/toml.h>

#include <array>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "common/config/range.h"
#include "firmware_iface/core/result.h"

namespace ae::config {

/// A parsed document: the root table and the name used in messages. Tables handed out by
/// `root()` point into it, so keep the document alive while reading.
struct Document {
  std::shared_ptr<const toml::table> table;
  std::string source;
};

/// Parse TOML text. A syntax error reads "SOURCE:LINE:COL: what" (invalid_input).
[[nodiscard]] Result<Document> parse(std::string_view text, const std::string& source);

/// Read and parse a file. A missing file is not_found; a folder, FIFO or unreadable file is
/// invalid_input; every message names the file.
[[nodiscard]] Result<Document> read_file(const std::filesystem::path& file);

class Table {
 public:
  /// @param[in] table   the table (must outlive the reader)
  /// @param[in] source  file name for messages
  /// @param[in] path    dotted path of the table ("" for the root, "camera", "layers[2]")
  Table(const toml::table& table, std::string source, std::string path = {});
  /// The root table of a document.
  [[nodiscard]] static Table root(const Document& doc) { return Table{*doc.table, doc.source, ""}; }

  [[nodiscard]] bool has(std::string_view key) const;

  [[nodiscard]] Result<std::string> string(std::string_view key);
  [[nodiscard]] Result<std::optional<std::string>> optional_string(std::string_view key);
  /// A string or an array of strings.
  [[nodiscard]] Result<std::optional<std::vector<std::string>>> optional_strings(std::string_view key);

  [[nodiscard]] Result<std::int64_t> integer(std::string_view key, std::int64_t min, std::int64_t max);
  [[nodiscard]] Result<std::optional<std::int64_t>> optional_integer(std::string_view key, std::int64_t min,
                                                                     std::int64_t max);
  /// An integer or a float; refuses NaN, inf and values outside `range`.
  [[nodiscard]] Result<double> number(std::string_view key, Range range);
  [[nodiscard]] Result<std::optional<double>> optional_number(std::string_view key, Range range);
  /// An array of exactly three finite numbers, each inside `range`.
  [[nodiscard]] Result<std::optional<std::array<double, 3>>> optional_vec3(std::string_view key, Range range);

  [[nodiscard]] Result<bool> boolean(std::string_view key, bool fallback);
  [[nodiscard]] Result<std::optional<bool>> optional_boolean(std::string_view key);

  [[nodiscard]] Result<Table> table(std::string_view key);
  [[nodiscard]] Result<std::optional<Table>> optional_table(std::string_view key);
  /// An array of tables ([[key]] sections or an array of inline tables); empty when absent.
  [[nodiscard]] Result<std::vector<Table>> tables(std::string_view key);

  /// The table's keys in file order (for tables keyed by data, e.g. channel names). Listing
  /// does not mark them as read.
  [[nodiscard]] std::vector<std::string> keys() const;
  /// Mark a key as read without a getter.
  void use(std::string_view key);
  /// An error naming the first key no getter asked for.
  [[nodiscard]] Status finish() const;

  /// "SOURCE:LINE:COL: PATH.KEY: message" at `key` (at the table when the key is absent).
  [[nodiscard]] Error error_at(std::string_view key, const std::string& message) const;
  /// "SOURCE:LINE:COL: PATH: message" at the table itself.
  [[nodiscard]] Error error_here(const std::string& message) const;
  /// 1-based line of the table (0 when unknown).
  [[nodiscard]] int line() const;
  [[nodiscard]] const std::string& source() const { return source_; }
  [[nodiscard]] std::string child_path(std::string_view key) const;

 private:
  [[nodiscard]] const toml::node* get(std::string_view key);
  [[nodiscard]] std::string where(const toml::source_region& region) const;

  const toml::table* table_;
  std::string source_;
  std::string path_;
  std::set<std::string, std::less<>> asked_;
};

/// Levenshtein distance, for "did you mean" suggestions.
[[nodiscard]] std::size_t edit_distance(std::string_view a, std::string_view b);

}  // namespace ae::config
