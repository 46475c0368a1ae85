// SPDX-License-Identifier: GPL-2.0-or-later
// Where drivers get their links: the real transports (system_links.h), a recorder that sends
// nothing (`edutainerctl encode`, tests), or emulators. A driver reopens through it after errors.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "controller/transport/libmodbus_link.h"
#include "controller/transport/usb_id.h"
#include "firmware_iface/link/hid_link.h"
#include "firmware_iface/link/modbus_link.h"
#include "firmware_iface/link/usb_link.h"

namespace ae::controller {

/// An open link plus how to ask whether it still works (false after "device gone" or a
/// dropped connection: the Writer then reopens).
template <typename Link>
struct Opened {
  std::unique_ptr<Link> link;
  std::function<bool()> alive = [] { return true; };
};

struct HidTarget {
  std::vector<UsbId> ids;                // any of these (a family can have several)
  std::optional<std::string> serial;     // match by serial, never by path
  std::optional<std::uint16_t> usage_page;
};

struct UsbTarget {
  std::vector<UsbId> ids;
  std::optional<std::string> serial;
  std::optional<int> claim_interface;
};

class LinkProvider {
 public:
  virtual ~LinkProvider() = default;
  /// @param[in] name  the device name errors carry ("blink1 2000ab12")
  [[nodiscard]] virtual Result<Opened<HidLink>> open_hid(const HidTarget& target, const std::string& name) = 0;
  [[nodiscard]] virtual Result<Opened<UsbLink>> open_usb(const UsbTarget& target, const std::string& name) = 0;
  /// Connected on return.
  [[nodiscard]] virtual Result<Opened<ModbusLink>> open_modbus(const ModbusEndpoint& endpoint,
                                                                const std::string& name) = 0;
};

/// The links of a driver: opens through the provider, remembers liveness, closes on request.
template <typename Link>
class LinkSlot {
 public:
  [[nodiscard]] bool is_open() const { return opened_.link != nullptr && opened_.alive(); }
  void close() { opened_ = {}; }
  void set(Opened<Link> opened) { opened_ = std::move(opened); }
  /// Drop the current link and keep the newly opened one, or pass on why it could not be opened
  /// (every driver's open() is this, around its own LinkProvider call).
  [[nodiscard]] Status reopen(Result<Opened<Link>> opened) {
    close();
    if (!opened) return opened.error();
    set(std::move(opened).value());
    return ok();
  }
  [[nodiscard]] Link& link() { return *opened_.link; }

 private:
  Opened<Link> opened_{nullptr, [] { return false; }};
};

}  // namespace ae::controller
