// SPDX-License-Identifier: GPL-2.0-or-later
// Fuzz targets of the config readers: any bytes as a TOML document, a Modbus map, the device
// catalogue, DMX fixtures and a recipe. None may crash, hang or trip a sanitizer; what they
// accept must hold the invariants their checks promise (else trap, which libFuzzer reports).
#include <cmath>
#include <string_view>

#include "common/config/config.h"
#include "common/config/devices/device_configs.h"
#include "pipeline/recipe/recipe.h"
#include "tests/fuzz/fuzz_input.h"

namespace ae::fuzz {
namespace {

bool finite_in(double v, config::Range r) { return std::isfinite(v) && v >= r.min && v <= r.max; }

}  // namespace

// Every error of the reader has the one form "fuzz.toml:LINE:COL: ..." and kind invalid_input.
void config_parse(Input in) {
  auto doc = config::parse(as_text(in), "fuzz.toml");
  if (!doc.ok()) {
    require(doc.error().kind() == ErrorKind::invalid_input);
    require(doc.error().message().rfind("fuzz.toml:", 0) == 0);
    return;
  }
  config::Table root = config::Table::root(*doc);
  for (const std::string& key : root.keys()) {
    (void)root.optional_number(key, {-1, 1});
    (void)root.optional_integer(key, 0, 10);
    (void)root.optional_strings(key);
    (void)root.optional_vec3(key, {-1, 1});
    (void)root.tables(key);
  }
  require(root.finish().ok());
}

// A parsed map must validate and encode without throwing.
void modbus_map_parse(Input in) {
  auto map = config::parse_modbus_map(as_text(in), "fuzz.toml");
  if (!map.ok()) return;
  require(fw::modbus::validate(*map).ok());
  for (const auto& w : fw::modbus::encode_colour(*map, {1000, 2000, 3000, 4000}, std::chrono::milliseconds{500}))
    require(!w.values.empty() && (w.function == fw::modbus::WriteFunction::fc16 || w.values.size() == 1));
  if (map->signature) require(fw::modbus::check_signature(*map->signature, fw::modbus::encode_signature(*map->signature)).ok());
}

void catalogue_parse(Input in) {
  auto cat = config::parse_catalogue(as_text(in), "fuzz.toml");
  if (!cat.ok()) return;
  for (const auto& e : *cat)
    require(fw::match(*cat, {e.vendor_id, e.product_id, e.usage_page, e.product.value_or(""), e.manufacturer.value_or("")}) !=
            nullptr);
}

void dmx_fixture_profiles(Input in) {
  auto profiles = config::parse_fixture_profiles(as_text(in), "fuzz.toml");
  if (!profiles.ok()) return;
  for (const auto& p : *profiles) {
    require(fw::dmx::validate(p).ok());
    require(fw::dmx::render(p, {1, 2, 3, 4}).size() == p.footprint);
  }
}

// An accepted recipe has every number finite and in range (validate_settings holds).
void recipe_parse(Input in) {
  auto r = recipe::parse_recipe(as_text(in), "fuzz.toml", "/nonexistent");
  if (!r.ok()) {
    require(r.error().kind() == ErrorKind::invalid_input);
    return;
  }
  require(recipe::validate_settings(*r).ok());
  require(finite_in(r->view.azimuth_deg, recipe::limits::angle_deg));
  require(finite_in(r->page.margin_mm, recipe::limits::margin_mm));
  require(finite_in(r->verify.min_iou, recipe::limits::min_iou));
  require(finite_in(r->render.shading.opacity, recipe::limits::opacity));
}

}  // namespace ae::fuzz
