// SPDX-License-Identifier: GPL-2.0-or-later
#include "common/config/config.h"

#include "common/files/read_file.h"

#include <fmt/format.h>

#include <algorithm>
#include <system_error>

namespace ae::config {
namespace fs = std::filesystem;

namespace {

constexpr std::uintmax_t kMaxConfigBytes = 16U << 20U;  // a hand-written config is never this big

Error invalid(std::string message) { return fail(ErrorKind::invalid_input, std::move(message)); }

}  // namespace

Result<Document> parse(std::string_view text, const std::string& source) {
  try {
    auto table = std::make_shared<toml::table>(toml::parse(text, source));
    return Document{std::move(table), source};
  } catch (const toml::parse_error& e) {
    return invalid(fmt::format("{}:{}:{}: {}", source, e.source().begin.line, e.source().begin.column,
                               e.description()));
  }
}

Result<Document> read_file(const fs::path& file) {
  auto text = files::read_file(file, kMaxConfigBytes);
  if (!text) return text.error();
  return parse(*text, file.string());
}

Table::Table(const toml::table& table, std::string source, std::string path)
    : table_{&table}, source_{std::move(source)}, path_{std::move(path)} {}

std::string Table::where(const toml::source_region& region) const {
  if (region.begin.line == 0) return source_;
  return fmt::format("{}:{}:{}", source_, region.begin.line, region.begin.column);
}

std::string Table::child_path(std::string_view key) const {
  return path_.empty() ? std::string{key} : fmt::format("{}.{}", path_, key);
}

int Table::line() const { return static_cast<int>(table_->source().begin.line); }

bool Table::has(std::string_view key) const { return table_->get(key) != nullptr; }

Error Table::error_at(std::string_view key, const std::string& message) const {
  const toml::node* node = table_->get(key);
  const auto& region = node != nullptr ? node->source() : table_->source();
  return invalid(fmt::format("{}: {}: {}", where(region), child_path(key), message));
}

Error Table::error_here(const std::string& message) const {
  if (path_.empty()) return invalid(fmt::format("{}: {}", where(table_->source()), message));
  return invalid(fmt::format("{}: {}: {}", where(table_->source()), path_, message));
}

const toml::node* Table::get(std::string_view key) {
  asked_.emplace(key);
  return table_->get(key);
}

Result<std::optional<std::string>> Table::optional_string(std::string_view key) {
  const toml::node* node = get(key);
  if (node == nullptr) return std::optional<std::string>{};
  if (const auto* s = node->as_string()) return std::optional<std::string>{s->get()};
  return error_at(key, "expected a string");
}

Result<std::string> Table::string(std::string_view key) {
  auto v = optional_string(key);
  if (!v) return v.error();
  if (!v->has_value()) return error_at(key, "missing (a string)");
  return **v;
}

Result<std::optional<std::vector<std::string>>> Table::optional_strings(std::string_view key) {
  const toml::node* node = get(key);
  if (node == nullptr) return std::optional<std::vector<std::string>>{};
  if (const auto* s = node->as_string()) return std::optional<std::vector<std::string>>{{s->get()}};
  const auto* array = node->as_array();
  if (array == nullptr) return error_at(key, "expected a string or an array of strings");
  std::vector<std::string> out;
  for (const toml::node& item : *array) {
    const auto* s = item.as_string();
    if (s == nullptr) return invalid(fmt::format("{}: {}: every entry must be a string", where(item.source()), child_path(key)));
    out.push_back(s->get());
  }
  return std::optional<std::vector<std::string>>{std::move(out)};
}

Result<std::optional<std::int64_t>> Table::optional_integer(std::string_view key, std::int64_t min, std::int64_t max) {
  const toml::node* node = get(key);
  if (node == nullptr) return std::optional<std::int64_t>{};
  const auto* i = node->as_integer();
  if (i == nullptr) return error_at(key, fmt::format("expected a whole number between {} and {}", min, max));
  const std::int64_t v = i->get();
  if (v < min || v > max) return error_at(key, fmt::format("{} is out of range: must be between {} and {}", v, min, max));
  return std::optional<std::int64_t>{v};
}

Result<std::int64_t> Table::integer(std::string_view key, std::int64_t min, std::int64_t max) {
  auto v = optional_integer(key, min, max);
  if (!v) return v.error();
  if (!v->has_value()) return error_at(key, fmt::format("missing (a whole number between {} and {})", min, max));
  return **v;
}

namespace {

std::optional<double> as_number(const toml::node& node) {
  if (const auto* f = node.as_floating_point()) return f->get();
  if (const auto* i = node.as_integer()) return static_cast<double>(i->get());
  return std::nullopt;
}

}  // namespace

Result<std::optional<double>> Table::optional_number(std::string_view key, Range range) {
  const toml::node* node = get(key);
  if (node == nullptr) return std::optional<double>{};
  const auto v = as_number(*node);
  if (!v) return error_at(key, "expected a number");
  if (auto problem = range_problem(*v, range)) return error_at(key, *problem);
  return std::optional<double>{*v};
}

Result<double> Table::number(std::string_view key, Range range) {
  auto v = optional_number(key, range);
  if (!v) return v.error();
  if (!v->has_value()) return error_at(key, "missing (a number)");
  return **v;
}

Result<std::optional<std::array<double, 3>>> Table::optional_vec3(std::string_view key, Range range) {
  const toml::node* node = get(key);
  if (node == nullptr) return std::optional<std::array<double, 3>>{};
  const auto* array = node->as_array();
  if (array == nullptr || array->size() != 3) return error_at(key, "expected an array of three numbers");
  std::array<double, 3> out{};
  for (std::size_t i = 0; i < 3; ++i) {
    const toml::node& item = *array->get(i);
    const auto v = as_number(item);
    if (!v) return error_at(key, "expected an array of three numbers");
    if (auto problem = range_problem(*v, range))
      return invalid(fmt::format("{}: {}[{}]: {}", where(item.source()), child_path(key), i, *problem));
    out[i] = *v;
  }
  return std::optional<std::array<double, 3>>{out};
}

Result<std::optional<bool>> Table::optional_boolean(std::string_view key) {
  const toml::node* node = get(key);
  if (node == nullptr) return std::optional<bool>{};
  if (const auto* b = node->as_boolean()) return std::optional<bool>{b->get()};
  return error_at(key, "expected true or false");
}

Result<bool> Table::boolean(std::string_view key, bool fallback) {
  auto v = optional_boolean(key);
  if (!v) return v.error();
  return v->value_or(fallback);
}

Result<std::optional<Table>> Table::optional_table(std::string_view key) {
  const toml::node* node = get(key);
  if (node == nullptr) return std::optional<Table>{};
  if (const auto* t = node->as_table()) return std::optional<Table>{Table{*t, source_, child_path(key)}};
  return error_at(key, "expected a table");
}

Result<Table> Table::table(std::string_view key) {
  auto t = optional_table(key);
  if (!t) return t.error();
  if (!t->has_value()) return error_at(key, "missing (a table)");
  return std::move(**t);
}

Result<std::vector<Table>> Table::tables(std::string_view key) {
  const toml::node* node = get(key);
  std::vector<Table> out;
  if (node == nullptr) return out;
  const auto* array = node->as_array();
  if (array == nullptr) return error_at(key, fmt::format("expected an array of tables ([[{}]])", key));
  for (std::size_t i = 0; i < array->size(); ++i) {
    const auto* t = array->get(i)->as_table();
    if (t == nullptr) return error_at(key, fmt::format("expected an array of tables ([[{}]])", key));
    out.emplace_back(*t, source_, fmt::format("{}[{}]", child_path(key), i + 1));
  }
  return out;
}

std::vector<std::string> Table::keys() const {
  std::vector<std::pair<toml::source_position, std::string>> found;
  for (const auto& [key, node] : *table_) found.emplace_back(key.source().begin, std::string{key.str()});
  std::stable_sort(found.begin(), found.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<std::string> out;
  out.reserve(found.size());
  for (auto& f : found) out.push_back(std::move(f.second));
  return out;
}

void Table::use(std::string_view key) { asked_.emplace(key); }

Status Table::finish() const {
  for (const std::string& name : keys()) {
    if (asked_.contains(name)) continue;
    std::string best;
    std::size_t best_distance = 3;  // suggest only close matches
    for (const std::string& known : asked_) {
      const std::size_t d = edit_distance(name, known);
      if (d < best_distance) {
        best_distance = d;
        best = known;
      }
    }
    const toml::key* key = nullptr;
    for (const auto& [k, node] : *table_)
      if (k.str() == name) key = &k;
    std::string message =
        fmt::format("{}: unknown key \"{}\"", key != nullptr ? where(key->source()) : source_, child_path(name));
    if (!best.empty()) message += fmt::format(" (did you mean \"{}\"?)", best);
    return invalid(std::move(message));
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

}  // namespace ae::config
