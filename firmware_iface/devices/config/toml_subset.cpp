// SPDX-License-Identifier: GPL-2.0-or-later
#include "firmware_iface/devices/config/toml_subset.h"

#include <algorithm>
#include <limits>
#include <utility>

namespace ae::fw::toml {
namespace {

bool is_bare(char c) {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
}

Entry* find_entry(Table& t, std::string_view key) {
  for (Entry& e : t)
    if (e.key == key) return &e;
  return nullptr;
}

class Parser {
 public:
  Parser(std::string_view text, const std::string& source) : text_{text}, source_{source} {}

  Result<Table> run() {
    Table root;
    Table* current = &root;
    while (true) {
      skip_blank_lines();
      if (at_end()) break;
      if (peek() == '[') {
        auto header = parse_header(root);
        if (!header) return header.error();
        current = *header;
      } else {
        // Messages already carry "source:line:", so errors pass through unchanged.
        if (auto st = parse_key_value(*current); !st) return st.error();
      }
    }
    return root;
  }

 private:
  // ---- scanning ----
  [[nodiscard]] bool at_end() const { return pos_ >= text_.size(); }
  [[nodiscard]] char peek() const { return at_end() ? '\0' : text_[pos_]; }
  char next() {
    const char c = text_[pos_++];
    if (c == '\n') ++line_;
    return c;
  }
  void skip_spaces() {
    while (!at_end() && (peek() == ' ' || peek() == '\t')) ++pos_;
  }
  void skip_comment() {
    if (peek() == '#')
      while (!at_end() && peek() != '\n') ++pos_;
  }
  // Whitespace, comments and newlines (between statements and inside arrays).
  void skip_blank_lines() {
    while (!at_end()) {
      skip_spaces();
      skip_comment();
      if (peek() == '\n' || peek() == '\r') {
        next();
      } else {
        break;
      }
    }
  }
  Error err(const std::string& message) const { return fail(source_ + ":" + std::to_string(line_) + ": " + message); }

  Status end_of_line() {
    skip_spaces();
    skip_comment();
    if (at_end()) return ok();
    if (peek() == '\r') ++pos_;
    if (peek() != '\n') return err(std::string("unexpected '") + peek() + "' after the value");
    next();
    return ok();
  }

  Result<std::string> parse_key() {
    skip_spaces();
    if (peek() == '"') return parse_string();
    std::string key;
    while (!at_end() && is_bare(peek())) key.push_back(next());
    if (key.empty()) return err(at_end() ? "expected a key" : std::string("expected a key, found '") + peek() + "'");
    if (peek() == '.') return err("dotted keys are not supported in this subset");
    return key;
  }

  // ---- statements ----
  Result<Table*> parse_header(Table& root) {
    const int line = line_;
    next();  // '['
    const bool array = peek() == '[';
    if (array) next();
    auto name = parse_key();
    if (!name) return name.error();
    skip_spaces();
    if (peek() != ']') return err("expected ']' after the table name");
    next();
    if (array) {
      if (peek() != ']') return err("expected ']]' after the array-of-tables name");
      next();
    }
    if (auto st = end_of_line(); !st) return st.error();
    const auto err_at = [&](const std::string& m) { return fail(source_ + ":" + std::to_string(line) + ": " + m); };
    Entry* e = find_entry(root, *name);
    if (array) {
      if (e == nullptr) {
        root.push_back({*name, Value{Array{}, line}});
        e = &root.back();
      }
      auto* arr = std::get_if<Array>(&e->value.data);
      if (arr == nullptr) return err_at("\"" + *name + "\" is already defined and is not an array of tables");
      arr->push_back(Value{Table{}, line});
      return &std::get<Table>(arr->back().data);
    }
    if (e != nullptr) return err_at("table [" + *name + "] is defined twice");
    root.push_back({*name, Value{Table{}, line}});
    return &std::get<Table>(root.back().value.data);
  }

  Status parse_key_value(Table& table) {
    const int line = line_;
    auto key = parse_key();
    if (!key) return key.error();
    skip_spaces();
    if (peek() != '=') return err("expected '=' after key \"" + *key + "\"");
    next();
    skip_spaces();
    auto value = parse_value(0);
    if (!value) return value.error();
    if (find_entry(table, *key) != nullptr) return fail(source_ + ":" + std::to_string(line) + ": duplicate key \"" + *key + "\"");
    table.push_back({std::move(*key), std::move(*value)});
    return end_of_line();
  }

  // ---- values ----
  Result<Value> parse_value(int depth) {
    if (depth > 8) return err("values nested too deeply");
    const int line = line_;
    const char c = peek();
    if (c == '"') {
      auto s = parse_string();
      if (!s) return s.error();
      return Value{std::move(*s), line};
    }
    if (c == '[') return parse_array(depth, line);
    if (c == '{') return parse_inline_table(depth, line);
    if (text_.substr(pos_, 4) == "true" && !is_bare(text_.size() > pos_ + 4 ? text_[pos_ + 4] : ' ')) {
      pos_ += 4;
      return Value{true, line};
    }
    if (text_.substr(pos_, 5) == "false" && !is_bare(text_.size() > pos_ + 5 ? text_[pos_ + 5] : ' ')) {
      pos_ += 5;
      return Value{false, line};
    }
    if (c == '+' || c == '-' || (c >= '0' && c <= '9')) return parse_integer(line);
    if (c == '\'') return err("literal strings ('...') are not supported in this subset");
    if (at_end() || c == '\n') return err("expected a value");
    return err(std::string("unexpected '") + c + "' where a value should start");
  }

  Result<std::string> parse_string() {
    next();  // opening quote
    if (text_.substr(pos_, 2) == "\"\"") return err("multi-line strings are not supported in this subset");
    std::string out;
    while (true) {
      if (at_end() || peek() == '\n') return err("unterminated string");
      const char c = next();
      if (c == '"') return out;
      if (c != '\\') {
        out.push_back(c);
        continue;
      }
      if (at_end()) return err("unterminated string");
      switch (next()) {
        case '"': out.push_back('"'); break;
        case '\\': out.push_back('\\'); break;
        case 'n': out.push_back('\n'); break;
        case 't': out.push_back('\t'); break;
        default: return err("unsupported escape in string");
      }
    }
  }

  Result<Value> parse_integer(int line) {
    std::string digits;
    while (!at_end() && (is_bare(peek()) || peek() == '+' || peek() == '.')) digits.push_back(next());
    bool negative = false;
    std::string_view d = digits;
    if (!d.empty() && (d[0] == '+' || d[0] == '-')) {
      negative = d[0] == '-';
      d.remove_prefix(1);
    }
    int base = 10;
    if (d.size() > 2 && d[0] == '0' && (d[1] == 'x' || d[1] == 'X')) {
      base = 16;
      d.remove_prefix(2);
    }
    if (d.empty()) return err("bad integer \"" + digits + "\"");
    std::uint64_t v = 0;
    char prev = '_';
    for (char ch : d) {
      if (ch == '_') {
        if (prev == '_') return err("bad integer \"" + digits + "\"");
        prev = ch;
        continue;
      }
      int digit = -1;
      if (ch >= '0' && ch <= '9') digit = ch - '0';
      else if (base == 16 && ch >= 'a' && ch <= 'f') digit = ch - 'a' + 10;
      else if (base == 16 && ch >= 'A' && ch <= 'F') digit = ch - 'A' + 10;
      if (digit < 0) {
        if (ch == '.' || ch == 'e' || ch == 'E') return err("floats are not supported in this subset: \"" + digits + "\"");
        return err("bad integer \"" + digits + "\"");
      }
      v = v * static_cast<std::uint64_t>(base) + static_cast<std::uint64_t>(digit);
      if (v > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max()))
        return err("integer out of range \"" + digits + "\"");
      prev = ch;
    }
    if (prev == '_') return err("bad integer \"" + digits + "\"");
    if (base == 10 && d.size() > 1 && d[0] == '0') return err("leading zeros are not allowed: \"" + digits + "\"");
    if (base == 16 && negative) return err("hex integers cannot be negative: \"" + digits + "\"");
    const auto s = static_cast<std::int64_t>(v);
    return Value{negative ? -s : s, line};
  }

  Result<Value> parse_array(int depth, int line) {
    next();  // '['
    Array items;
    while (true) {
      skip_blank_lines();
      if (at_end()) return err("unterminated array");
      if (peek() == ']') {
        next();
        return Value{std::move(items), line};
      }
      auto item = parse_value(depth + 1);
      if (!item) return item.error();
      items.push_back(std::move(*item));
      skip_blank_lines();
      if (at_end()) return err("unterminated array");
      if (peek() == ',') {
        next();
      } else if (peek() != ']') {
        return err("expected ',' or ']' in array");
      }
    }
  }

  Result<Value> parse_inline_table(int depth, int line) {
    next();  // '{'
    Table t;
    skip_spaces();
    if (peek() == '}') {
      next();
      return Value{std::move(t), line};
    }
    while (true) {
      auto key = parse_key();
      if (!key) return key.error();
      skip_spaces();
      if (peek() != '=') return err("expected '=' after key \"" + *key + "\"");
      next();
      skip_spaces();
      auto value = parse_value(depth + 1);
      if (!value) return value.error();
      if (find_entry(t, *key) != nullptr) return err("duplicate key \"" + *key + "\" in inline table");
      t.push_back({std::move(*key), std::move(*value)});
      skip_spaces();
      if (peek() == ',') {
        next();
        continue;
      }
      if (peek() == '}') {
        next();
        return Value{std::move(t), line};
      }
      return err("expected ',' or '}' in inline table (inline tables must fit on one line)");
    }
  }

  std::string_view text_;
  const std::string& source_;
  std::size_t pos_ = 0;
  int line_ = 1;
};

}  // namespace

Result<Table> parse(std::string_view text, const std::string& source) { return Parser{text, source}.run(); }

const char* type_name(const Value& v) {
  switch (v.data.index()) {
    case 0: return "integer";
    case 1: return "boolean";
    case 2: return "string";
    case 3: return "array";
    default: return "table";
  }
}

// ---- Reader -----------------------------------------------------------------------------------

Reader::Reader(const Table& table, std::string source, int line, std::string path)
    : table_{&table}, source_{std::move(source)}, line_{line}, path_{std::move(path)} {}

std::string Reader::qualified(std::string_view key) const {
  return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
}

Error Reader::error_at(int line, const std::string& message) const {
  return fail(source_ + ":" + std::to_string(line) + ": " + message);
}

void Reader::use(std::string_view key) {
  if (std::find(used_.begin(), used_.end(), key) == used_.end()) used_.emplace_back(key);
}

bool Reader::has(std::string_view key) const {
  return std::any_of(table_->begin(), table_->end(), [&](const Entry& e) { return e.key == key; });
}

const Value* Reader::find(std::string_view key) {
  for (const Entry& e : *table_) {
    if (e.key == key) {
      use(key);
      return &e.value;
    }
  }
  return nullptr;
}

Result<std::optional<std::int64_t>> Reader::optional_integer(std::string_view key, std::int64_t min,
                                                             std::int64_t max) {
  const Value* v = find(key);
  if (v == nullptr) return std::optional<std::int64_t>{};
  const auto* i = std::get_if<std::int64_t>(&v->data);
  if (i == nullptr) return error_at(v->line, "\"" + qualified(key) + "\" must be an integer, not a " + type_name(*v));
  if (*i < min || *i > max)
    return error_at(v->line, "\"" + qualified(key) + "\" = " + std::to_string(*i) + " is out of range " +
                                 std::to_string(min) + ".." + std::to_string(max));
  return std::optional<std::int64_t>{*i};
}

Result<std::int64_t> Reader::integer(std::string_view key, std::int64_t min, std::int64_t max) {
  auto v = optional_integer(key, min, max);
  if (!v) return v.error();
  if (!v->has_value()) return error_at(line_, "missing integer \"" + qualified(key) + "\"");
  return **v;
}

Result<std::optional<std::string>> Reader::optional_string(std::string_view key) {
  const Value* v = find(key);
  if (v == nullptr) return std::optional<std::string>{};
  const auto* s = std::get_if<std::string>(&v->data);
  if (s == nullptr) return error_at(v->line, "\"" + qualified(key) + "\" must be a string, not a " + type_name(*v));
  return std::optional<std::string>{*s};
}

Result<std::string> Reader::string(std::string_view key) {
  auto v = optional_string(key);
  if (!v) return v.error();
  if (!v->has_value()) return error_at(line_, "missing string \"" + qualified(key) + "\"");
  return **v;
}

Result<bool> Reader::boolean(std::string_view key, bool fallback) {
  const Value* v = find(key);
  if (v == nullptr) return fallback;
  const auto* b = std::get_if<bool>(&v->data);
  if (b == nullptr) return error_at(v->line, "\"" + qualified(key) + "\" must be true or false, not a " + type_name(*v));
  return *b;
}

Result<std::optional<Reader>> Reader::optional_table(std::string_view key) {
  const Value* v = find(key);
  if (v == nullptr) return std::optional<Reader>{};
  const auto* t = std::get_if<Table>(&v->data);
  if (t == nullptr) return error_at(v->line, "\"" + qualified(key) + "\" must be a table, not a " + type_name(*v));
  return std::optional<Reader>{Reader{*t, source_, v->line, qualified(key)}};
}

Result<Reader> Reader::table(std::string_view key) {
  auto v = optional_table(key);
  if (!v) return v.error();
  if (!v->has_value()) return error_at(line_, "missing table \"" + qualified(key) + "\"");
  return std::move(**v);
}

Result<std::vector<Reader>> Reader::tables(std::string_view key) {
  std::vector<Reader> out;
  const Value* v = find(key);
  if (v == nullptr) return out;
  const auto* a = std::get_if<Array>(&v->data);
  if (a == nullptr) return error_at(v->line, "\"" + qualified(key) + "\" must be an array of tables, not a " + type_name(*v));
  for (std::size_t i = 0; i < a->size(); ++i) {
    const Value& item = (*a)[i];
    const auto* t = std::get_if<Table>(&item.data);
    if (t == nullptr) return error_at(item.line, "\"" + qualified(key) + "\" item " + std::to_string(i) + " must be a table");
    out.emplace_back(*t, source_, item.line, qualified(key) + "[" + std::to_string(i) + "]");
  }
  return out;
}

Status Reader::finish() const {
  for (const Entry& e : *table_) {
    if (std::find(used_.begin(), used_.end(), e.key) == used_.end())
      return error_at(e.value.line, "unknown key \"" + qualified(e.key) + "\"");
  }
  return ok();
}

}  // namespace ae::fw::toml
