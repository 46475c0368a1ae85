// SPDX-License-Identifier: GPL-2.0-or-later
#include "optics/light_set.h"

#include <array>

#include <fmt/format.h>
#include <fmt/ranges.h>

namespace ae::optics {

namespace {

struct BuiltinSet {
  std::string_view name;
  std::string_view label;
  std::array<std::string_view, 3> lights;  // red, green, blue
};

constexpr std::array<BuiltinSet, 3> kSets = {{
    {"led", "LEDs (630, 525, 460 nm)", {"red-led", "green-led", "blue-led"}},
    {"gel", "gels over a white lamp (Lee 106, 139, 119)", {"red-gel", "green-gel", "blue-gel"}},
    {"ideal", "ideal block filters", {"red", "green", "blue"}},
}};

}  // namespace

std::vector<std::string> LightSet::light_names() const {
  std::vector<std::string> out;
  for (const char* primary : {"red", "green", "blue"})
    if (auto it = by_primary.find(primary); it != by_primary.end()) out.push_back(it->second.name);
  return out;
}

const std::vector<std::string>& builtin_light_set_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const BuiltinSet& set : kSets) out.emplace_back(set.name);
    return out;
  }();
  return names;
}

Result<LightSet> light_set_from_names(std::string name, std::string label,
                                      const std::vector<std::string>& light_names) {
  auto lights = light_map(light_names);
  if (!lights) return lights.error().context(fmt::format("failed to make the light set \"{}\"", name));
  LightSet set;
  set.name = std::move(name);
  set.label = std::move(label);
  set.by_primary = std::move(lights).value();
  set.provenance = "color.md §2 (built-in lights)";
  return set;
}

Result<LightSet> builtin_light_set(std::string_view name) {
  for (const BuiltinSet& set : kSets) {
    if (set.name != name) continue;
    return light_set_from_names(std::string(set.name), std::string(set.label),
                                {std::string(set.lights[0]), std::string(set.lights[1]), std::string(set.lights[2])});
  }
  return fail(ErrorKind::invalid_input,
              fmt::format("unknown light set \"{}\" (known: {})", name, fmt::join(builtin_light_set_names(), ", ")));
}

}  // namespace ae::optics
