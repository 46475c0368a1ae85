// SPDX-License-Identifier: GPL-2.0-or-later
// HidLink over hidapi 0.13.1 (hidraw backend). hidapi has no hot-plug in any release, so
// arrivals and removals are found by a periodic rescan (see presence_tracker.h).
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "firmware_iface/link/usb_id.h"
#include "firmware_iface/link/hid_link.h"

namespace ae::controller {

/// One HID interface as hid_enumerate() reports it.
struct HidDeviceInfo {
  UsbId id;
  std::string serial;        // may be empty (device has none, or no permission on some backends)
  std::string path;          // "/dev/hidraw3": changes on replug, never used to match
  std::string manufacturer;
  std::string product;
  std::uint16_t release = 0;  // bcdDevice
  std::uint16_t usage_page = 0;
  std::uint16_t usage = 0;
  int interface_number = -1;
  bool accessible = true;     // false when we may not open the node (udev rule or group missing)
};

/// hid_init() exactly once per process (thread-safe); later calls return the first result.
[[nodiscard]] Status hidapi_init();

/// The HID interfaces whose VID:PID is in `filter` (all interfaces when `filter` is empty).
[[nodiscard]] Result<std::vector<HidDeviceInfo>> hid_enumerate_devices(std::span<const UsbId> filter);

/// The stable identity of a HID device for rescans: "27b8:01ed/2000ab12" (VID:PID/serial; the
/// interface number is appended for multi-interface devices without a serial), never the path.
[[nodiscard]] std::string presence_key(const HidDeviceInfo& device);

/// The presence keys of the devices in `filter`, one per device: feed to a PresenceTracker,
/// e.g. PresenceTracker{[ids] { return hid_presence_keys(ids); }, 2s} (hidapi has no hot-plug).
[[nodiscard]] Result<std::vector<std::string>> hid_presence_keys(std::span<const UsbId> filter);

/// What to open: VID:PID plus optional serial and usage page; `path` only for diagnostics tools.
struct HidOpenSpec {
  UsbId id;
  std::optional<std::string> serial;
  std::optional<std::uint16_t> usage_page;
  std::optional<std::string> path;
};

class HidapiLink final : public HidLink {
 public:
  /// Find the device by VID:PID and serial (never by path unless asked) and open it.
  /// @param[in] spec  what to match
  /// @param[in] name  the device's name in every error, e.g. "blink1 2000ab12"
  [[nodiscard]] static Result<std::unique_ptr<HidapiLink>> open(const HidOpenSpec& spec, std::string name);

  ~HidapiLink() override;
  HidapiLink(const HidapiLink&) = delete;
  HidapiLink& operator=(const HidapiLink&) = delete;

  [[nodiscard]] Status send_feature(std::span<const std::uint8_t> report) override;
  [[nodiscard]] Result<Bytes> get_feature(std::uint8_t id, std::size_t size) override;
  [[nodiscard]] Status send_output(std::span<const std::uint8_t> report) override;
  [[nodiscard]] Result<Bytes> read_input(std::size_t size, std::chrono::milliseconds timeout) override;

  [[nodiscard]] const HidDeviceInfo& info() const { return info_; }

 private:
  struct Handle;
  HidapiLink(std::unique_ptr<Handle> handle, HidDeviceInfo info, std::string name);
  /// The error of a failed call; ErrorKind::device_gone tells the owner to reopen.
  [[nodiscard]] Error io_error(const char* operation, int err);

  std::unique_ptr<Handle> handle_;
  HidDeviceInfo info_;
  std::string name_;
};

}  // namespace ae::controller
