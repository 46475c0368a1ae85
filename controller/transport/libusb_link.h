// SPDX-License-Identifier: GPL-2.0-or-later
// UsbLink over libusb 1.0.26: a shared context, enumeration with a catalogue filter, open by
// VID:PID + serial, control transfers with a timeout, and hot-plug notifications where the
// platform has them (else the owner rescans, see presence_tracker.h).
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "firmware_iface/link/usb_id.h"
#include "firmware_iface/link/usb_link.h"

struct libusb_context;
struct libusb_device_handle;
struct libusb_device;

namespace ae::controller {

struct UsbDeviceInfo {
  UsbId id;
  std::uint8_t bus = 0;
  std::uint8_t address = 0;
  std::string serial;        // empty when the device has none or could not be opened
  std::string manufacturer;
  std::string product;
  bool accessible = true;    // false when opening failed with LIBUSB_ERROR_ACCESS
};

/// A device arrived or left (from a hot-plug callback).
struct UsbPresenceEvent {
  enum class Kind { arrived, left };
  Kind kind;
  UsbId id;
  std::uint8_t bus = 0;
  std::uint8_t address = 0;
};

class UsbContext {
 public:
  [[nodiscard]] static Result<std::shared_ptr<UsbContext>> create();
  ~UsbContext();
  UsbContext(const UsbContext&) = delete;
  UsbContext& operator=(const UsbContext&) = delete;

  /// Devices whose VID:PID is in `filter` (all when empty). Strings are read when the device
  /// can be opened; otherwise `accessible` is false and the strings stay empty.
  [[nodiscard]] Result<std::vector<UsbDeviceInfo>> enumerate(std::span<const UsbId> filter);

  /// libusb_has_capability(LIBUSB_CAP_HAS_HOTPLUG).
  [[nodiscard]] bool hotplug_supported() const;
  /// Register arrival/removal callbacks for `ids` (includes the devices present now). Fails when
  /// hot-plug is unsupported: the caller then rescans periodically.
  [[nodiscard]] Status watch(std::span<const UsbId> ids);
  /// Run libusb's event handling for at most `timeout` and return the events collected.
  [[nodiscard]] std::vector<UsbPresenceEvent> poll(std::chrono::milliseconds timeout);

  [[nodiscard]] libusb_context* raw() const { return ctx_; }
  /// Called from libusb's hot-plug callback (event thread): queue only.
  void record(const UsbPresenceEvent& event);

 private:
  UsbContext() = default;

  libusb_context* ctx_ = nullptr;
  std::vector<int> callbacks_;
  std::mutex events_mutex_;
  std::vector<UsbPresenceEvent> events_;
};

struct UsbOpenSpec {
  UsbId id;
  std::optional<std::string> serial;
  /// Claim this interface (detaching a kernel driver) before transfers; HID-class devices need
  /// it, vendor-class control transfers to the device (uDMX) do not.
  std::optional<int> claim_interface;
  std::chrono::milliseconds timeout{500};
};

class LibusbLink final : public UsbLink {
 public:
  /// @param[in] name  the device's name in every error, e.g. "udmx 0001"
  [[nodiscard]] static Result<std::unique_ptr<LibusbLink>> open(std::shared_ptr<UsbContext> context,
                                                                const UsbOpenSpec& spec, std::string name);
  ~LibusbLink() override;
  LibusbLink(const LibusbLink&) = delete;
  LibusbLink& operator=(const LibusbLink&) = delete;

  [[nodiscard]] Status control_out(const ControlSetup& setup, std::span<const std::uint8_t> data) override;
  [[nodiscard]] Result<Bytes> control_in(const ControlSetup& setup, std::uint16_t length) override;


 private:
  LibusbLink(std::shared_ptr<UsbContext> context, libusb_device_handle* handle, std::optional<int> claimed,
             std::chrono::milliseconds timeout, std::string name);
  /// The error of a failed transfer: ErrorKind::device_gone for LIBUSB_ERROR_NO_DEVICE,
  /// ErrorKind::timeout for LIBUSB_ERROR_TIMEOUT (OLA #1009: after host sleep a dongle times out
  /// until it is reopened), so the owner reopens on either.
  [[nodiscard]] Error transfer_error(const char* operation, int rc);

  std::shared_ptr<UsbContext> context_;
  libusb_device_handle* handle_ = nullptr;
  std::optional<int> claimed_;
  std::chrono::milliseconds timeout_;
  std::string name_;
};

/// "device gone (LIBUSB_ERROR_NO_DEVICE)" for a libusb error code.
[[nodiscard]] std::string libusb_reason(int rc);
/// The ErrorKind of a libusb error code (NO_DEVICE: device_gone, TIMEOUT: timeout, IO: io).
[[nodiscard]] ErrorKind libusb_error_kind(int rc);

}  // namespace ae::controller
