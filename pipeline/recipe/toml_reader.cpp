// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/recipe/toml_reader.h"

#include <algorithm>
#include <fmt/format.h>

namespace ae::recipe {

TomlTableReader::TomlTableReader(const toml::table& table, std::string source, std::string path)
    : table_{table}, source_{std::move(source)}, path_{std::move(path)} {}

std::string TomlTableReader::where(const toml::source_region& region) const {
  if (region.begin.line == 0) return source_;
  return fmt::format("{}:{}:{}", source_, region.begin.line, region.begin.column);
}

std::string TomlTableReader::qualified(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

std::string TomlTableReader::child_path(const std::string& key) const { return qualified(key); }

Error TomlTableReader::error_at(const std::string& key, const std::string& message) const {
  const toml::node* node = table_.get(key);
  const auto& region = node != nullptr ? node->source() : table_.source();
  return fail(fmt::format("{}: {}: {}", where(region), qualified(key), message));
}

const toml::node* TomlTableReader::get(const std::string& key) {
  asked_.insert(key);
  return table_.get(key);
}

Result<std::optional<std::string>> TomlTableReader::string(const std::string& key) {
  const toml::node* node = get(key);
  if (node == nullptr) return std::optional<std::string>{};
  if (const auto* s = node->as_string()) return std::optional<std::string>{s->get()};
  return error_at(key, "expected a string");
}

Result<std::optional<double>> TomlTableReader::number(const std::string& key) {
  const toml::node* node = get(key);
  if (node == nullptr) return std::optional<double>{};
  if (const auto* f = node->as_floating_point()) return std::optional<double>{f->get()};
  if (const auto* i = node->as_integer()) return std::optional<double>{double(i->get())};
  return error_at(key, "expected a number");
}

Result<std::optional<std::int64_t>> TomlTableReader::integer(const std::string& key) {
  const toml::node* node = get(key);
  if (node == nullptr) return std::optional<std::int64_t>{};
  if (const auto* i = node->as_integer()) return std::optional<std::int64_t>{i->get()};
  return error_at(key, "expected a whole number");
}

Result<std::optional<bool>> TomlTableReader::boolean(const std::string& key) {
  const toml::node* node = get(key);
  if (node == nullptr) return std::optional<bool>{};
  if (const auto* b = node->as_boolean()) return std::optional<bool>{b->get()};
  return error_at(key, "expected true or false");
}

Result<std::optional<std::vector<std::string>>> TomlTableReader::strings(const std::string& key) {
  const toml::node* node = get(key);
  if (node == nullptr) return std::optional<std::vector<std::string>>{};
  if (const auto* s = node->as_string()) return std::optional<std::vector<std::string>>{{s->get()}};
  const auto* array = node->as_array();
  if (array == nullptr) return error_at(key, "expected a string or an array of strings");
  std::vector<std::string> out;
  for (const toml::node& item : *array) {
    const auto* s = item.as_string();
    if (s == nullptr) return fail(fmt::format("{}: {}: every entry must be a string", where(item.source()), qualified(key)));
    out.push_back(s->get());
  }
  return std::optional<std::vector<std::string>>{std::move(out)};
}

Result<std::optional<std::array<double, 3>>> TomlTableReader::vec3(const std::string& key) {
  const toml::node* node = get(key);
  if (node == nullptr) return std::optional<std::array<double, 3>>{};
  const auto* array = node->as_array();
  if (array == nullptr || array->size() != 3) return error_at(key, "expected an array of three numbers");
  std::array<double, 3> out{};
  for (std::size_t i = 0; i < 3; ++i) {
    const toml::node& item = *array->get(i);
    if (const auto* f = item.as_floating_point()) out[i] = f->get();
    else if (const auto* n = item.as_integer()) out[i] = double(n->get());
    else return error_at(key, "expected an array of three numbers");
  }
  return std::optional<std::array<double, 3>>{out};
}

Result<const toml::table*> TomlTableReader::table(const std::string& key) {
  const toml::node* node = get(key);
  if (node == nullptr) return static_cast<const toml::table*>(nullptr);
  if (const auto* t = node->as_table()) return t;
  return error_at(key, "expected a table");
}

Result<std::vector<const toml::table*>> TomlTableReader::tables(const std::string& key) {
  const toml::node* node = get(key);
  std::vector<const toml::table*> out;
  if (node == nullptr) return out;
  const auto* array = node->as_array();
  if (array == nullptr) return error_at(key, fmt::format("expected an array of tables ([[{}]])", key));
  for (const toml::node& item : *array) {
    const auto* t = item.as_table();
    if (t == nullptr) return error_at(key, fmt::format("expected an array of tables ([[{}]])", key));
    out.push_back(t);
  }
  return out;
}

Status TomlTableReader::reject_unknown_keys() const {
  for (const auto& [key, node] : table_) {
    const std::string name{key.str()};
    if (asked_.contains(name)) continue;
    std::string best;
    std::size_t best_distance = 3;  // suggest only close matches
    for (const std::string& known : asked_) {
      const std::size_t d = edit_distance(name, known);
      if (d < best_distance) { best_distance = d; best = known; }
    }
    std::string message = fmt::format("{}: unknown key \"{}\"", where(key.source()), qualified(name));
    if (!best.empty()) message += fmt::format(" (did you mean \"{}\"?)", best);
    return fail(message);
  }
  return ok();
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

}  // namespace ae::recipe
