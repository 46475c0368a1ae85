// SPDX-License-Identifier: GPL-2.0-or-later
#include "daemon/service/light_pool.h"

#include "controller/devices/address.h"

namespace ae::daemon {

LightPool::LightPool(controller::LinkProvider& links, controller::Catalogue catalogue,
                     std::filesystem::path devices_dir, const Clock& clock, controller::WriterConfig writer)
    : links_{links},
      catalogue_{std::move(catalogue)},
      devices_dir_{std::move(devices_dir)},
      clock_{clock},
      writer_{writer} {
  // Device-side watchdogs where they exist (devices.md §7): the blink(1) server tickle, re-armed
  // by the Writer's keep-alive at half this (Kuando's keep-alive is always on).
  driver_options_.blink1_tickle = kBlink1Tickle;
}

LightPool::~LightPool() { stop_all(); }

Result<std::unique_ptr<controller::Driver>> LightPool::make(const std::string& address) const {
  auto parsed = controller::parse_address(address);
  if (!parsed) return parsed.error();
  const controller::DriverContext context{links_, catalogue_, devices_dir_, driver_options_};
  return controller::make_driver(controller::default_registry(), *parsed, context);
}

Status LightPool::check(const std::string& address) const {
  if (lights_.contains(address)) return ok();
  auto driver = make(address);
  if (!driver) return driver.error();
  return ok();
}

Result<std::shared_ptr<controller::Light>> LightPool::get(const std::string& address) {
  if (auto it = lights_.find(address); it != lights_.end()) return it->second;
  auto driver = make(address);
  if (!driver) return driver.error();
  auto light = std::make_shared<controller::Light>(std::move(*driver), clock_, writer_);
  light->start();
  lights_.emplace(address, light);
  return light;
}

std::vector<std::shared_ptr<controller::Light>> LightPool::all() const {
  std::vector<std::shared_ptr<controller::Light>> out;
  out.reserve(lights_.size());
  for (const auto& [address, light] : lights_) out.push_back(light);
  return out;
}

void LightPool::stop_all() {
  for (auto& [address, light] : lights_) light->stop();
}

}  // namespace ae::daemon
