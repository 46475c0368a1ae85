// SPDX-License-Identifier: GPL-2.0-or-later
// A small, strict parser for the TOML subset of configs/devices/*.toml (firmware_iface may use
// the standard library only, so the full toml++ stays in controller/).
//
// Supported: comments, `key = value` with bare keys ([A-Za-z0-9_-]), [table] and [[array.of.tables]]
// headers with one name each, basic strings "..." (escapes \" \\ \n \t), integers (decimal with
// optional sign and _ separators, 0x hex), true/false, arrays (may span lines, trailing comma
// allowed) and one-line inline tables. Floats, dates, dotted keys, literal and multi-line
// strings are errors, so a file that parses here also parses with any TOML 1.0 parser.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "firmware_iface/core/result.h"

namespace ae::fw::toml {

struct Value;
struct Entry;
using Array = std::vector<Value>;
using Table = std::vector<Entry>;  ///< in file order; keys are unique

struct Value {
  std::variant<std::int64_t, bool, std::string, Array, Table> data;
  int line = 0;  ///< 1-based line where the value starts
};

struct Entry {
  std::string key;
  Value value;
};

/// Parse a whole document into its root table.
/// @param[in] text    file contents
/// @param[in] source  file name for messages: "source:line: what went wrong"
[[nodiscard]] Result<Table> parse(std::string_view text, const std::string& source);

/// The name of a value's type, for messages ("integer", "string", "table" ...).
[[nodiscard]] const char* type_name(const Value& v);

/// Typed, strict access to one table: every getter names source:line in its error, and finish()
/// rejects keys nobody asked for (typos in a config file must not pass silently).
class Reader {
 public:
  Reader(const Table& table, std::string source, int line, std::string path = {});

  [[nodiscard]] const Value* find(std::string_view key);
  [[nodiscard]] bool has(std::string_view key) const;

  [[nodiscard]] Result<std::int64_t> integer(std::string_view key, std::int64_t min, std::int64_t max);
  [[nodiscard]] Result<std::optional<std::int64_t>> optional_integer(std::string_view key, std::int64_t min,
                                                                     std::int64_t max);
  [[nodiscard]] Result<std::string> string(std::string_view key);
  [[nodiscard]] Result<std::optional<std::string>> optional_string(std::string_view key);
  [[nodiscard]] Result<bool> boolean(std::string_view key, bool fallback);
  [[nodiscard]] Result<Reader> table(std::string_view key);
  [[nodiscard]] Result<std::optional<Reader>> optional_table(std::string_view key);
  /// An array of tables ([[key]] sections or an array of inline tables); empty if absent.
  [[nodiscard]] Result<std::vector<Reader>> tables(std::string_view key);

  /// The table's own entries (for maps keyed by data, e.g. channel names).
  [[nodiscard]] const Table& entries() const { return *table_; }
  /// Mark a key as used without reading it through a getter.
  void use(std::string_view key);
  /// An error if any key was never read.
  [[nodiscard]] Status finish() const;

  /// "source:line: message" for a value.
  [[nodiscard]] Error error_at(int line, const std::string& message) const;
  [[nodiscard]] int line() const { return line_; }
  [[nodiscard]] const std::string& source() const { return source_; }

 private:
  [[nodiscard]] std::string qualified(std::string_view key) const;

  const Table* table_;
  std::string source_;
  int line_;
  std::string path_;
  std::vector<std::string> used_;
};

}  // namespace ae::fw::toml
