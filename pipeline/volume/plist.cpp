// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/volume/plist.h"

#include <charconv>
#include <cstdlib>
#include <optional>

namespace ae::volume {

namespace {

struct Tag {
  std::string name;   // without '/', e.g. "dict"
  bool closing = false;
  bool self_closing = false;
};

class Parser {
 public:
  explicit Parser(std::string_view xml) : s_{xml} {}

  Result<PlistValue> document() {
    // Prolog: <?xml ...?>, <!DOCTYPE ...>, comments, then <plist ...>.
    auto tag = next_tag();
    if (!tag.ok()) return tag.error();
    if (tag->name != "plist" || tag->closing) return err("expected <plist>, found " + show(*tag));
    if (tag->self_closing) return err("empty <plist/>");
    auto value = parse_value_from(next_tag());
    if (!value.ok()) return value.error();
    auto end = next_tag();
    if (!end.ok()) return end.error();
    if (end->name != "plist" || !end->closing) return err("expected </plist>, found " + show(*end));
    return value;
  }

 private:
  std::string_view s_;
  std::size_t pos_ = 0;

  [[nodiscard]] int line() const {
    int n = 1;
    for (std::size_t i = 0; i < pos_ && i < s_.size(); ++i) n += s_[i] == '\n' ? 1 : 0;
    return n;
  }
  [[nodiscard]] Error err(const std::string& what) const {
    return fail("line " + std::to_string(line()) + ": " + what);
  }
  static std::string show(const Tag& t) {
    return std::string("<") + (t.closing ? "/" : "") + t.name + (t.self_closing ? "/" : "") + ">";
  }

  // The next element tag, skipping text, the XML declaration, DOCTYPE and comments.
  Result<Tag> next_tag() {
    while (true) {
      const auto lt = s_.find('<', pos_);
      if (lt == std::string_view::npos) {
        pos_ = s_.size();
        return err("unexpected end of document");
      }
      pos_ = lt;
      if (s_.substr(pos_, 4) == "<!--") {
        const auto end = s_.find("-->", pos_);
        if (end == std::string_view::npos) return err("unterminated comment");
        pos_ = end + 3;
        continue;
      }
      if (s_.substr(pos_, 2) == "<?" || s_.substr(pos_, 2) == "<!") {
        const auto end = s_.find('>', pos_);
        if (end == std::string_view::npos) return err("unterminated declaration");
        pos_ = end + 1;
        continue;
      }
      const auto gt = s_.find('>', pos_);
      if (gt == std::string_view::npos) return err("unterminated tag");
      std::string_view body = s_.substr(pos_ + 1, gt - pos_ - 1);
      Tag tag;
      if (!body.empty() && body.front() == '/') {
        tag.closing = true;
        body.remove_prefix(1);
      }
      if (!body.empty() && body.back() == '/') {
        tag.self_closing = true;
        body.remove_suffix(1);
      }
      const auto name_end = body.find_first_of(" \t\r\n");
      tag.name = std::string(body.substr(0, name_end));
      pos_ = gt + 1;
      return tag;
    }
  }

  // Raw text up to the closing tag `</name>`, entity-decoded.
  Result<std::string> text_until(const std::string& name) {
    const std::string close = "</" + name + ">";
    const auto end = s_.find(close, pos_);
    if (end == std::string_view::npos) return err("missing " + close);
    std::string_view raw = s_.substr(pos_, end - pos_);
    pos_ = end + close.size();
    return decode_entities(raw);
  }

  Result<std::string> decode_entities(std::string_view raw) const {
    std::string out;
    out.reserve(raw.size());
    for (std::size_t i = 0; i < raw.size(); ++i) {
      if (raw[i] != '&') {
        out += raw[i];
        continue;
      }
      const auto semi = raw.find(';', i);
      if (semi == std::string_view::npos) return err("unterminated entity");
      const std::string_view ent = raw.substr(i + 1, semi - i - 1);
      if (ent == "amp") out += '&';
      else if (ent == "lt") out += '<';
      else if (ent == "gt") out += '>';
      else if (ent == "quot") out += '"';
      else if (ent == "apos") out += '\'';
      else if (!ent.empty() && ent[0] == '#') {
        const bool hex = ent.size() > 1 && (ent[1] == 'x' || ent[1] == 'X');
        const std::string digits(ent.substr(hex ? 2 : 1));
        char* end = nullptr;
        const unsigned long cp = std::strtoul(digits.c_str(), &end, hex ? 16 : 10);
        if (digits.empty() || *end != '\0' || cp > 0x10FFFF) return err("bad character reference &" + std::string(ent) + ";");
        append_utf8(out, static_cast<std::uint32_t>(cp));
      } else {
        return err("unknown entity &" + std::string(ent) + ";");
      }
      i = semi;
    }
    return out;
  }

  static void append_utf8(std::string& out, std::uint32_t cp) {
    if (cp < 0x80) {
      out += static_cast<char>(cp);
    } else if (cp < 0x800) {
      out += static_cast<char>(0xC0 | (cp >> 6));
      out += static_cast<char>(0x80 | (cp & 0x3F));
    } else if (cp < 0x10000) {
      out += static_cast<char>(0xE0 | (cp >> 12));
      out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (cp & 0x3F));
    } else {
      out += static_cast<char>(0xF0 | (cp >> 18));
      out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
      out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (cp & 0x3F));
    }
  }

  static std::string_view trim(std::string_view v) {
    while (!v.empty() && (v.front() == ' ' || v.front() == '\t' || v.front() == '\r' || v.front() == '\n')) v.remove_prefix(1);
    while (!v.empty() && (v.back() == ' ' || v.back() == '\t' || v.back() == '\r' || v.back() == '\n')) v.remove_suffix(1);
    return v;
  }

  Result<PlistValue> parse_value_from(Result<Tag> tag_result) {
    if (!tag_result.ok()) return tag_result.error();
    const Tag tag = std::move(tag_result).value();
    if (tag.closing) return err("expected a value, found " + show(tag));
    PlistValue v;
    const std::string& n = tag.name;
    if (n == "true" || n == "false") {
      v.kind = PlistValue::Kind::boolean;
      v.boolean = n == "true";
      if (!tag.self_closing) {
        auto t = text_until(n);
        if (!t.ok()) return t.error();
      }
      return v;
    }
    if (n == "dict") return tag.self_closing ? dict_value() : parse_dict();
    if (n == "array") {
      v.kind = PlistValue::Kind::array;
      return tag.self_closing ? Result<PlistValue>{v} : parse_array();
    }
    if (n == "string" || n == "date" || n == "data" || n == "integer" || n == "real") {
      std::string text;
      if (!tag.self_closing) {
        auto t = text_until(n);
        if (!t.ok()) return t.error();
        text = std::move(t).value();
      }
      if (n == "integer") return parse_integer(text);
      if (n == "real") return parse_real(text);
      v.kind = PlistValue::Kind::string;
      v.text = std::move(text);
      return v;
    }
    return err("unknown plist element " + show(tag));
  }

  static PlistValue dict_value() {
    PlistValue v;
    v.kind = PlistValue::Kind::dict;
    return v;
  }

  Result<PlistValue> parse_integer(const std::string& text) const {
    const std::string_view t = trim(text);
    PlistValue v;
    v.kind = PlistValue::Kind::integer;
    const auto [p, ec] = std::from_chars(t.data(), t.data() + t.size(), v.integer);
    if (ec != std::errc{} || p != t.data() + t.size() || t.empty()) return err("bad integer \"" + text + "\"");
    v.real = static_cast<double>(v.integer);
    return v;
  }

  Result<PlistValue> parse_real(const std::string& text) const {
    const std::string t(trim(text));
    PlistValue v;
    v.kind = PlistValue::Kind::real;
    char* end = nullptr;
    v.real = std::strtod(t.c_str(), &end);
    if (t.empty() || *end != '\0') return err("bad real \"" + text + "\"");
    return v;
  }

  Result<PlistValue> parse_array() {
    PlistValue v;
    v.kind = PlistValue::Kind::array;
    while (true) {
      auto tag = next_tag();
      if (!tag.ok()) return tag.error();
      if (tag->closing) {
        if (tag->name != "array") return err("expected </array>, found " + show(*tag));
        return v;
      }
      auto item = parse_value_from(std::move(tag));
      if (!item.ok()) return item.error();
      v.items.push_back(std::move(item).value());
    }
  }

  Result<PlistValue> parse_dict() {
    PlistValue v = dict_value();
    while (true) {
      auto tag = next_tag();
      if (!tag.ok()) return tag.error();
      if (tag->closing) {
        if (tag->name != "dict") return err("expected </dict>, found " + show(*tag));
        return v;
      }
      if (tag->name != "key") return err("expected <key> in <dict>, found " + show(*tag));
      std::string key;
      if (!tag->self_closing) {
        auto k = text_until("key");
        if (!k.ok()) return k.error();
        key = std::move(k).value();
      }
      auto item = parse_value_from(next_tag());
      if (!item.ok()) return item.error().context("key \"" + key + "\"");
      v.entries.emplace_back(std::move(key), std::move(item).value());
    }
  }
};

}  // namespace

const PlistValue* PlistValue::find(std::string_view key) const {
  if (kind != Kind::dict) return nullptr;
  for (const auto& [k, v] : entries)
    if (k == key) return &v;
  return nullptr;
}

Result<PlistValue> parse_plist(std::string_view xml) { return Parser{xml}.document(); }

Result<std::string> plist_string(const PlistValue& dict, std::string_view key) {
  const PlistValue* v = dict.find(key);
  if (v == nullptr) return fail("missing key \"" + std::string(key) + "\"");
  if (v->kind != PlistValue::Kind::string) return fail("key \"" + std::string(key) + "\": expected a string");
  return v->text;
}

Result<std::vector<double>> plist_numbers(const PlistValue& dict, std::string_view key, std::size_t count) {
  const PlistValue* v = dict.find(key);
  if (v == nullptr) return fail("missing key \"" + std::string(key) + "\"");
  const std::string what = "key \"" + std::string(key) + "\": expected an array of " + std::to_string(count) + " numbers";
  if (v->kind != PlistValue::Kind::array || v->items.size() != count) return fail(what);
  std::vector<double> out;
  for (const PlistValue& item : v->items) {
    if (!item.is_number()) return fail(what);
    out.push_back(item.real);
  }
  return out;
}

}  // namespace ae::volume
