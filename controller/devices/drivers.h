// SPDX-License-Identifier: GPL-2.0-or-later
// One driver per family, each in controller/devices/families/<family>_driver.cpp: a thin
// composition of that family's pure encoder (firmware_iface) and one link. Each factory takes
// where to find the device and a LinkProvider; nothing opens until Driver::open().
#pragma once

#include <memory>
#include <string>

#include "controller/devices/driver.h"
#include "controller/devices/links.h"
#include "firmware_iface/modbus_map.h"

namespace ae::controller {

/// Options some families take (from the CLI or the daemon's config).
struct DriverOptions {
  Millis blink1_tickle{0};               // arm the blink(1) server-tickle watchdog with this timeout (0 = off)
  bool blink1_keep_state = true;         // on expiry keep the colour rather than play the pattern
  std::uint8_t kuando_keepalive_s = 15;  // keep-alive timeout sent (refresh every 10 s)
  int blinkstick_leds = 1;               // > 1: send whole frames (reports 6-9)
  bool modbus_check_signature = true;
};

/// Everything a HID driver needs: the name errors carry and what to open.
struct HidDriverSpec {
  std::string name;
  HidTarget target;
};

[[nodiscard]] std::unique_ptr<Driver> make_blink1_driver(LinkProvider& links, HidDriverSpec spec, DriverOptions opt);
[[nodiscard]] std::unique_ptr<Driver> make_blinkstick_driver(LinkProvider& links, HidDriverSpec spec,
                                                             DriverOptions opt);
[[nodiscard]] std::unique_ptr<Driver> make_luxafor_driver(LinkProvider& links, HidDriverSpec spec);
[[nodiscard]] std::unique_ptr<Driver> make_kuando_driver(LinkProvider& links, HidDriverSpec spec, DriverOptions opt);
[[nodiscard]] std::unique_ptr<Driver> make_embrava_driver(LinkProvider& links, HidDriverSpec spec);
[[nodiscard]] std::unique_ptr<Driver> make_delcom_driver(LinkProvider& links, HidDriverSpec spec);
[[nodiscard]] std::unique_ptr<Driver> make_lamp_hid_driver(LinkProvider& links, HidDriverSpec spec);

/// uDMX: R, G, B at DMX channels `channel`..`channel`+2 (1-based).
[[nodiscard]] std::unique_ptr<Driver> make_udmx_driver(LinkProvider& links, std::string name, UsbTarget target,
                                                       int channel);

/// A register-map dimmer (configs/devices/NAME.toml) over Modbus TCP or RTU.
[[nodiscard]] std::unique_ptr<Driver> make_modbus_map_driver(LinkProvider& links, std::string name,
                                                             ModbusEndpoint endpoint, fw::modbus::ModbusMap map,
                                                             DriverOptions opt);
/// The Edutainer lamp's Modbus register set (edutainer_lamp_protocol.h).
[[nodiscard]] std::unique_ptr<Driver> make_lamp_modbus_driver(LinkProvider& links, std::string name,
                                                              ModbusEndpoint endpoint);

/// OLA: R, G, B at DMX channels `channel`..`channel`+2 (1-based) of one universe of the local olad.
[[nodiscard]] std::unique_ptr<Driver> make_ola_driver(LinkProvider& links, std::string name, OlaTarget target,
                                                      int channel);

/// A virtual light (`sim:NAME`): keeps its state in memory, never fails.
[[nodiscard]] std::unique_ptr<Driver> make_sim_driver(std::string name);

}  // namespace ae::controller
