// SPDX-License-Identifier: GPL-2.0-or-later
// configs/devices/dmx-fixtures.toml -> fw::dmx::FixtureProfile (the checks are fw::dmx::validate).
#include <algorithm>
#include <array>

#include "common/config/devices/device_configs.h"

namespace ae::config {
namespace {

using fw::dmx::FixtureProfile;
using fw::dmx::Role;

constexpr std::array<std::pair<std::string_view, Role>, 5> kRoles{
    {{"r", Role::r}, {"g", Role::g}, {"b", Role::b}, {"w", Role::w}, {"dimmer", Role::dimmer}}};

Result<FixtureProfile> parse_profile(Table& t) {
  FixtureProfile p;
  auto name = t.string("name");
  if (!name) return name.error();
  p.name = *name;
  auto footprint = t.integer("footprint", 1, 512);
  if (!footprint) return footprint.error();
  p.footprint = static_cast<std::uint16_t>(*footprint);
  auto resolution = t.optional_integer("resolution", 8, 16);
  if (!resolution) return resolution.error();
  p.resolution = static_cast<std::uint8_t>(resolution->value_or(8));
  auto channels = t.table("channels");
  if (!channels) return channels.error();
  for (const std::string& key : channels->keys()) {
    const auto it = std::find_if(kRoles.begin(), kRoles.end(), [&](const auto& r) { return r.first == key; });
    if (it == kRoles.end())
      return channels->error_at(key, "unknown channel role \"" + key + "\" (use r, g, b, w, dimmer)");
    auto offset = channels->integer(key, 0, 511);
    if (!offset) return offset.error();
    p.channels.push_back({it->second, static_cast<std::uint16_t>(*offset)});
  }
  auto fixed = t.tables("fixed");
  if (!fixed) return fixed.error();
  for (Table& f : *fixed) {
    auto offset = f.integer("offset", 0, 511);
    if (!offset) return offset.error();
    auto value = f.integer("value", 0, 255);
    if (!value) return value.error();
    if (auto st = f.finish(); !st) return st.error();
    p.fixed.push_back({static_cast<std::uint16_t>(*offset), static_cast<std::uint8_t>(*value)});
  }
  if (auto st = t.finish(); !st) return st.error();
  if (auto st = fw::dmx::validate(p); !st) return t.error_here(st.error().message());
  return p;
}

}  // namespace

Result<std::vector<FixtureProfile>> parse_fixture_profiles(const Document& doc) {
  const std::string what = "failed to load dmx fixtures " + doc.source;
  Table root = Table::root(doc);
  auto fixtures = root.tables("fixture");
  if (!fixtures) return fixtures.error().context(what);
  if (auto st = root.finish(); !st) return st.error().context(what);
  if (fixtures->empty()) return root.error_here("no [[fixture]] tables").context(what);
  std::vector<FixtureProfile> out;
  for (Table& t : *fixtures) {
    auto p = parse_profile(t);
    if (!p) return p.error().context(what);
    if (std::any_of(out.begin(), out.end(), [&](const FixtureProfile& o) { return o.name == p->name; }))
      return t.error_at("name", "fixture \"" + p->name + "\" is defined twice").context(what);
    out.push_back(std::move(*p));
  }
  return out;
}

Result<std::vector<FixtureProfile>> parse_fixture_profiles(std::string_view toml_text, const std::string& source) {
  auto doc = parse(toml_text, source);
  if (!doc) return doc.error().context("failed to load dmx fixtures " + source);
  return parse_fixture_profiles(*doc);
}

}  // namespace ae::config
