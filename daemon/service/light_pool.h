// SPDX-License-Identifier: GPL-2.0-or-later
// Every light the daemon drives, keyed by its address, each a controller::Light in thread mode
// (its Writer does the device I/O on a thread of its own, so the frame loop never blocks).
// Opened through the registry and a LinkProvider, never a transport directly. A reload asks for
// its lights again and gets the running ones back: device handles, reconnect state and the last
// frame survive (QLC+ lost its I/O on project loads, devices.md §11).
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "common/clock/clock.h"
#include "controller/devices/catalogue.h"
#include "controller/devices/light.h"
#include "controller/devices/links.h"
#include "controller/devices/registry.h"

namespace ae::daemon {

/// The blink(1) watchdog timeout the daemon arms (v204 firmware caps it near 62 s).
inline constexpr controller::Millis kBlink1Tickle{30000};

class LightPool {
 public:
  /// @param[in] links, clock  must outlive the pool
  LightPool(controller::LinkProvider& links, controller::Catalogue catalogue, std::filesystem::path devices_dir,
            const Clock& clock, controller::WriterConfig writer = {});
  ~LightPool();
  LightPool(const LightPool&) = delete;
  LightPool& operator=(const LightPool&) = delete;

  /// Check an address without opening anything: it parses and the registry can build its driver
  /// (known family, a map file that exists and parses). Errors name the address.
  [[nodiscard]] Status check(const std::string& address) const;

  /// The running light for `address`, built and started on first use. Not thread-safe (the
  /// daemon calls it from its reload path only, under its reload lock).
  [[nodiscard]] Result<std::shared_ptr<controller::Light>> get(const std::string& address);

  /// Every light opened so far (those a reload dropped included: shutdown turns them off too).
  [[nodiscard]] std::vector<std::shared_ptr<controller::Light>> all() const;

  /// Stop every writer thread (after the shutdown fade).
  void stop_all();

 private:
  [[nodiscard]] Result<std::unique_ptr<controller::Driver>> make(const std::string& address) const;

  controller::LinkProvider& links_;
  controller::Catalogue catalogue_;
  std::filesystem::path devices_dir_;
  const Clock& clock_;
  controller::WriterConfig writer_;
  controller::DriverOptions driver_options_;
  std::map<std::string, std::shared_ptr<controller::Light>> lights_;
};

}  // namespace ae::daemon
