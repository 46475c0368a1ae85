// SPDX-License-Identifier: GPL-2.0-or-later
#include "optics/ink_file.h"

#include <array>
#include <cmath>
#include <set>

#include <fmt/format.h>

#include "common/config/config.h"

namespace ae::optics {

namespace {

constexpr std::array<std::string_view, 3> kPrimaryOrder = {"red", "green", "blue"};
constexpr config::Range kPrimaryRange{0.0, kMaxPrimary};
constexpr config::Range kYuleNielsenRange{1.0, 10.0};
// A 50 % patch printing below 0 % or above 100 % is impossible; within that, dot loss is allowed.
constexpr config::Range kTviRange{-0.5, 0.5};

std::array<float, 3> tint_for(std::string_view reveals) {
  if (reveals == "red") return {1, 0, 0};
  if (reveals == "green") return {0, 1, 0};
  return {0, 0, 1};
}

Result<Primaries> parse_primaries(config::Table t) {
  Primaries out{};
  for (std::size_t i = 0; i < kPrimaryCount; ++i) {
    const std::string_view key = primary_name(static_cast<Primary>(i));
    auto v = t.number(key, kPrimaryRange);
    if (!v) return v.error();
    out[i] = *v;
  }
  // Relative luminance is defined against paper; a file whose paper is not 1 holds absolute
  // reflectances or a mistake, and rescaling it silently would hide which.
  if (std::abs(out[0] - 1.0) > 1e-9)
    return t.error_at("paper", fmt::format("paper is {}, must be 1: primaries are relative to paper (divide every "
                                           "value by paper's)",
                                           out[0]));
  AE_TRY(t.finish(), "in primaries");
  return out;
}

Result<Light> parse_light(config::Table& t, const std::string& source, const std::string& provenance, InkFit& fit) {
  Light light;
  auto name = t.string("name");
  if (!name) return name.error();
  if (name->empty()) return t.error_at("name", "a light needs a name");
  light.name = *name;
  auto label = t.optional_string("label");
  if (!label) return label.error();
  light.label = label->value_or(light.name);
  auto reveals = t.string("reveals");
  if (!reveals) return reveals.error();
  if (*reveals != "red" && *reveals != "green" && *reveals != "blue")
    return t.error_at("reveals", fmt::format("\"{}\" is not a primary: use red, green or blue", *reveals));
  light.reveals = *reveals;
  auto primaries_table = t.table("primaries");
  if (!primaries_table) return primaries_table.error();
  auto primaries = parse_primaries(std::move(primaries_table).value());
  if (!primaries) return primaries.error();
  light.primaries = *primaries;
  light.primaries_source = provenance.empty() ? source : fmt::format("{}: {}", source, provenance);
  light.tint = tint_for(light.reveals);
  auto n = t.optional_number("yule_nielsen_n", kYuleNielsenRange);
  if (!n) return n.error();
  fit.yule_nielsen_n = *n;
  auto tvi = t.optional_vec3("tvi_at_50", kTviRange);
  if (!tvi) return tvi.error();
  fit.tvi_at_50 = *tvi;
  AE_TRY(t.finish(), fmt::format("in light \"{}\"", light.name));
  return light;
}

// A TOML basic string: quotes, backslashes and control characters escaped.
std::string toml_string(std::string_view text) {
  std::string out = "\"";
  for (const char ch : text) {
    const auto u = static_cast<unsigned char>(ch);
    if (ch == '"' || ch == '\\') {
      out += '\\';
      out += ch;
    } else if (ch == '\n') {
      out += "\\n";
    } else if (ch == '\t') {
      out += "\\t";
    } else if (u < 0x20 || u == 0x7f) {
      out += fmt::format("\\u{:04X}", static_cast<unsigned>(u));
    } else {
      out += ch;
    }
  }
  return out + '"';
}

Result<LightSet> from_document(const config::Document& doc) {
  const std::string& source = doc.source;
  config::Table root = config::Table::root(doc);
  const auto bad = [](const Error& e) { return e.context("failed to read the ink file"); };

  auto version = root.integer("version", 1, 1000);
  if (!version) return bad(version.error());
  if (*version != kInkFileVersion)
    return bad(root.error_at(
        "version", fmt::format("version {} is not known (this program reads version {})", *version, kInkFileVersion)));
  LightSet set;
  auto name = root.string("name");
  if (!name) return bad(name.error());
  set.name = *name;
  auto label = root.optional_string("label");
  if (!label) return bad(label.error());
  set.label = label->value_or(fmt::format("measured inks ({})", set.name));
  auto provenance = root.string("provenance");
  if (!provenance) return bad(provenance.error());
  set.provenance = *provenance;

  auto lights = root.tables("light");
  if (!lights) return bad(lights.error());
  if (lights->empty()) return bad(root.error_at("light", "no [[light]] given: an ink file needs at least one"));
  std::set<std::string, std::less<>> names;
  for (config::Table& t : *lights) {
    InkFit fit;
    auto light = parse_light(t, source, set.provenance, fit);
    if (!light) return bad(light.error());
    if (!names.insert(light->name).second)
      return bad(t.error_at("name", fmt::format("light \"{}\" is given twice", light->name)));
    if (set.by_primary.contains(light->reveals))
      return bad(t.error_at("reveals", fmt::format("a light revealing {} is already given (\"{}\"): one per primary",
                                                   light->reveals, set.by_primary.at(light->reveals).name)));
    if (fit.yule_nielsen_n || fit.tvi_at_50) set.fit_by_primary[light->reveals] = fit;
    set.by_primary.emplace(light->reveals, *std::move(light));
  }
  AE_TRY(root.finish(), "failed to read the ink file");
  return set;
}

}  // namespace

Result<LightSet> parse_ink_file(std::string_view text, const std::string& source) {
  auto doc = config::parse(text, source);
  if (!doc) return doc.error().context("failed to read the ink file");
  return from_document(*doc);
}

Result<LightSet> read_ink_file(const std::filesystem::path& file) {
  auto doc = config::read_file(file);
  if (!doc) return doc.error().context("failed to read the ink file");
  return from_document(*doc);
}

std::string format_ink_file(const LightSet& set, std::string_view provenance) {
  std::string out;
  out += "# Anatomical Edutainer ink file: the measured model of one print's inks under its lights.\n";
  out += "# primaries: relative luminance of paper, C, M, Y, MY, CY, CM, CMY under each light (paper = 1).\n";
  out += fmt::format("version = {}\n", kInkFileVersion);
  out += fmt::format("name = {}\n", toml_string(set.name));
  out += fmt::format("label = {}\n", toml_string(set.label));
  out += fmt::format("provenance = {}\n", toml_string(provenance));
  for (const std::string_view primary : kPrimaryOrder) {
    const auto it = set.by_primary.find(std::string(primary));
    if (it == set.by_primary.end()) continue;
    const Light& light = it->second;
    out += "\n[[light]]\n";
    out += fmt::format("name = {}\n", toml_string(light.name));
    out += fmt::format("label = {}\n", toml_string(light.label));
    out += fmt::format("reveals = {}\n", toml_string(primary));
    out += "primaries = { ";
    for (std::size_t i = 0; i < kPrimaryCount; ++i)
      out += fmt::format("{}{} = {}", i == 0 ? "" : ", ", primary_name(static_cast<Primary>(i)),
                         // paper is 1 by definition; writing it exactly keeps the file readable.
                         i == 0 ? 1.0 : light.primaries[i]);
    out += " }\n";
    if (const auto fit = set.fit_by_primary.find(std::string(primary)); fit != set.fit_by_primary.end()) {
      if (fit->second.yule_nielsen_n) out += fmt::format("yule_nielsen_n = {}\n", *fit->second.yule_nielsen_n);
      if (fit->second.tvi_at_50) {
        const auto& t = *fit->second.tvi_at_50;
        out += fmt::format("tvi_at_50 = [{}, {}, {}]\n", t[0], t[1], t[2]);
      }
    }
  }
  return out;
}

}  // namespace ae::optics
