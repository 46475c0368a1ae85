// SPDX-License-Identifier: GPL-2.0-or-later
// Where drivers get their links: the real transports (system_links.h), a recorder that sends
// nothing (`edutainerctl encode`, tests), or emulators. A driver reopens through it after errors.
// Whether a link still works travels in its errors (ae::ErrorKind::device_gone, timeout, io):
// the Writer closes and reopens on those; there is no side channel.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "firmware_iface/link/dmx_link.h"
#include "firmware_iface/link/hid_link.h"
#include "firmware_iface/link/modbus_endpoint.h"
#include "firmware_iface/link/modbus_link.h"
#include "firmware_iface/link/usb_id.h"
#include "firmware_iface/link/usb_link.h"

namespace ae::controller {

/// An open link, owned by the driver that asked for it.
template <typename Link>
using Opened = std::unique_ptr<Link>;

struct HidTarget {
  std::vector<UsbId> ids;             // any of these (a family can have several)
  std::optional<std::string> serial;  // match by serial, never by path
  std::optional<std::uint16_t> usage_page;
};

struct UsbTarget {
  std::vector<UsbId> ids;
  std::optional<std::string> serial;
  std::optional<int> claim_interface;
};

/// One DMX universe of the olad on this machine (libola's client talks to 127.0.0.1 only).
struct OlaTarget {
  std::uint16_t rpc_port = 9010;  // olad's default (--rpc-port)
  std::uint32_t universe = 0;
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
  /// Connected on return. Not every provider has OLA (emulators): the default says so
  /// (ErrorKind::not_found).
  [[nodiscard]] virtual Result<Opened<DmxLink>> open_ola(const OlaTarget& target, const std::string& name) {
    static_cast<void>(target);
    return fail(ErrorKind::not_found,
                "failed to open " + name + ": no OLA universes here (this link provider has none)");
  }
};

/// The link of a driver: opens through the provider, closes on request (the Writer closes it
/// after an error of kind device_gone, timeout or io).
template <typename Link>
class LinkSlot {
 public:
  [[nodiscard]] bool is_open() const { return opened_ != nullptr; }
  void close() { opened_.reset(); }
  void set(Opened<Link> opened) { opened_ = std::move(opened); }
  /// Drop the current link and keep the newly opened one, or pass on why it could not be opened
  /// (every driver's open() is this, around its own LinkProvider call).
  [[nodiscard]] Status reopen(Result<Opened<Link>> opened) {
    close();
    if (!opened) return opened.error();
    set(std::move(opened).value());
    return ok();
  }
  [[nodiscard]] Link& link() { return *opened_; }

 private:
  Opened<Link> opened_;
};

}  // namespace ae::controller
