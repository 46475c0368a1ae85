// SPDX-License-Identifier: GPL-2.0-or-later
// The XML is parsed by pugixml (iterative, so deep documents cannot overflow the stack); this
// file only maps its elements to PlistValue, with a nesting limit, and parses numbers without
// the C locale's help (std::from_chars: "2.5" is 2.5 under a comma-decimal locale too).
#include "pipeline/volume/plist.h"

#include <pugixml.hpp>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <string>

namespace ae::volume {

namespace {

class Converter {
 public:
  explicit Converter(std::string_view xml) : xml_{xml} {}

  Result<PlistValue> document() {
    pugi::xml_document doc;
    // parse_default: entities, CDATA, EOL normalisation; comments, PIs and DOCTYPE are dropped.
    const pugi::xml_parse_result parsed = doc.load_buffer(xml_.data(), xml_.size(), pugi::parse_default, pugi::encoding_utf8);
    if (!parsed) {
      std::string what = parsed.description();
      if (!what.empty()) what[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(what[0])));
      if (parsed.status == pugi::status_end_element_mismatch && parsed.offset >= static_cast<std::ptrdiff_t>(xml_.size()))
        what = "unexpected end of document";
      return fail(ErrorKind::invalid_input, "line " + std::to_string(line_at(parsed.offset)) + ": malformed XML: " + what);
    }
    const pugi::xml_node root = doc.document_element();
    if (std::string_view(root.name()) != "plist") return err(root, "expected <plist>, found <" + std::string(root.name()) + ">");
    const pugi::xml_node first = next_element(root.first_child());
    if (!first) return err(root, "empty <plist>");
    if (const pugi::xml_node extra = next_element(first.next_sibling()))
      return err(extra, "expected </plist>, found <" + std::string(extra.name()) + ">");
    return value(first, 1);
  }

 private:
  std::string_view xml_;

  [[nodiscard]] int line_at(std::ptrdiff_t offset) const {
    const auto end = static_cast<std::size_t>(std::clamp<std::ptrdiff_t>(offset, 0, static_cast<std::ptrdiff_t>(xml_.size())));
    return 1 + static_cast<int>(std::count(xml_.begin(), xml_.begin() + static_cast<std::ptrdiff_t>(end), '\n'));
  }
  [[nodiscard]] Error err(const pugi::xml_node& at, const std::string& what) const {
    return fail(ErrorKind::invalid_input, "line " + std::to_string(line_at(at.offset_debug())) + ": " + what);
  }

  // The first element at or after `n` (text between elements is whitespace in a plist).
  static pugi::xml_node next_element(pugi::xml_node n) {
    while (n && n.type() != pugi::node_element) n = n.next_sibling();
    return n;
  }

  static std::string_view trim(std::string_view v) {
    const auto space = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; };
    while (!v.empty() && space(v.front())) v.remove_prefix(1);
    while (!v.empty() && space(v.back())) v.remove_suffix(1);
    return v;
  }

  Result<PlistValue> value(const pugi::xml_node& n, int depth) const {
    if (depth > max_plist_depth)
      return err(n, "values nested deeper than " + std::to_string(max_plist_depth) + " levels");
    const std::string_view name = n.name();
    PlistValue v;
    if (name == "true" || name == "false") {
      v.kind = PlistValue::Kind::boolean;
      v.boolean = name == "true";
      return v;
    }
    if (name == "array") {
      v.kind = PlistValue::Kind::array;
      for (pugi::xml_node c = next_element(n.first_child()); c; c = next_element(c.next_sibling())) {
        auto item = value(c, depth + 1);
        if (!item.ok()) return item.error();
        v.items.push_back(std::move(item).value());
      }
      return v;
    }
    if (name == "dict") return dict(n, depth);
    if (name == "string" || name == "date" || name == "data") {
      v.kind = PlistValue::Kind::string;
      v.text = n.text().get();
      return v;
    }
    if (name == "integer") return integer(n);
    if (name == "real") return real(n);
    return err(n, "unknown plist element <" + std::string(name) + ">");
  }

  Result<PlistValue> dict(const pugi::xml_node& n, int depth) const {
    PlistValue v;
    v.kind = PlistValue::Kind::dict;
    for (pugi::xml_node k = next_element(n.first_child()); k; k = next_element(k.next_sibling())) {
      if (std::string_view(k.name()) != "key") return err(k, "expected <key> in <dict>, found <" + std::string(k.name()) + ">");
      std::string key = k.text().get();
      const pugi::xml_node item_node = next_element(k.next_sibling());
      if (!item_node) return err(k, "key \"" + key + "\" has no value");
      auto item = value(item_node, depth + 1);
      if (!item.ok()) return item.error().context("key \"" + key + "\"");
      v.entries.emplace_back(std::move(key), std::move(item).value());
      k = item_node;
    }
    return v;
  }

  Result<PlistValue> integer(const pugi::xml_node& n) const {
    const std::string_view text = n.text().get();
    std::string_view t = trim(text);
    if (!t.empty() && t.front() == '+') t.remove_prefix(1);
    PlistValue v;
    v.kind = PlistValue::Kind::integer;
    const auto [p, ec] = std::from_chars(t.data(), t.data() + t.size(), v.integer);
    if (t.empty() || ec != std::errc{} || p != t.data() + t.size()) return err(n, "bad integer \"" + std::string(text) + "\"");
    v.real = static_cast<double>(v.integer);
    return v;
  }

  Result<PlistValue> real(const pugi::xml_node& n) const {
    const std::string_view text = n.text().get();
    auto r = parse_plist_real(text);
    if (!r.ok()) return err(n, "bad real \"" + std::string(text) + "\"");
    PlistValue v;
    v.kind = PlistValue::Kind::real;
    v.real = *r;
    return v;
  }
};

}  // namespace

Result<double> parse_plist_real(std::string_view text) {
  std::string_view t = text;
  const auto space = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; };
  while (!t.empty() && space(t.front())) t.remove_prefix(1);
  while (!t.empty() && space(t.back())) t.remove_suffix(1);
  if (!t.empty() && t.front() == '+') t.remove_prefix(1);
  double v = 0.0;
  const auto [p, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  if (t.empty() || ec != std::errc{} || p != t.data() + t.size())
    return fail(ErrorKind::invalid_input, "bad real \"" + std::string(text) + "\"");
  return v;
}

PlistValue::PlistValue() = default;
PlistValue::~PlistValue() = default;
PlistValue::PlistValue(const PlistValue&) = default;
PlistValue::PlistValue(PlistValue&&) noexcept = default;
PlistValue& PlistValue::operator=(const PlistValue&) = default;
PlistValue& PlistValue::operator=(PlistValue&&) noexcept = default;

const PlistValue* PlistValue::find(std::string_view key) const {
  if (kind != Kind::dict) return nullptr;
  for (const auto& [k, v] : entries)
    if (k == key) return &v;
  return nullptr;
}

Result<PlistValue> parse_plist(std::string_view xml) { return Converter{xml}.document(); }

Result<std::string> plist_string(const PlistValue& dict, std::string_view key) {
  const PlistValue* v = dict.find(key);
  if (v == nullptr) return fail(ErrorKind::invalid_input, "missing key \"" + std::string(key) + "\"");
  if (v->kind != PlistValue::Kind::string)
    return fail(ErrorKind::invalid_input, "key \"" + std::string(key) + "\": expected a string");
  return v->text;
}

Result<std::vector<double>> plist_numbers(const PlistValue& dict, std::string_view key, std::size_t count) {
  const PlistValue* v = dict.find(key);
  if (v == nullptr) return fail(ErrorKind::invalid_input, "missing key \"" + std::string(key) + "\"");
  const std::string what = "key \"" + std::string(key) + "\": expected an array of " + std::to_string(count) + " numbers";
  if (v->kind != PlistValue::Kind::array || v->items.size() != count) return fail(ErrorKind::invalid_input, what);
  std::vector<double> out;
  for (const PlistValue& item : v->items) {
    if (!item.is_number()) return fail(ErrorKind::invalid_input, what);
    out.push_back(item.real);
  }
  return out;
}

}  // namespace ae::volume
