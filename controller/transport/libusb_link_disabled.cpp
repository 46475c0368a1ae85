// SPDX-License-Identifier: GPL-2.0-or-later
// The raw USB transport in a build without libusb (AE_WITH_LIBUSB=OFF): the same API, where every
// call that would reach a device fails with one clear message. HID and Modbus lights still work.
#include "controller/transport/libusb_link.h"

namespace ae::controller {

namespace {

Error not_built(const std::string& what) {
  return fail(what + ": this build has no raw USB transport (configured with AE_WITH_LIBUSB=OFF)");
}

}  // namespace

std::string libusb_reason(int rc) { return "libusb error " + std::to_string(rc) + " (built without libusb)"; }

Result<std::shared_ptr<UsbContext>> UsbContext::create() { return not_built("failed to initialise libusb"); }
UsbContext::~UsbContext() = default;
Result<std::vector<UsbDeviceInfo>> UsbContext::enumerate(std::span<const UsbId> /*filter*/) {
  return not_built("failed to enumerate USB devices");
}
bool UsbContext::hotplug_supported() const { return false; }
Status UsbContext::watch(std::span<const UsbId> /*ids*/) { return not_built("failed to watch USB devices"); }
std::vector<UsbPresenceEvent> UsbContext::poll(std::chrono::milliseconds /*timeout*/) { return {}; }
void UsbContext::record(const UsbPresenceEvent& event) {
  const std::lock_guard lock{events_mutex_};
  events_.push_back(event);
}

Result<std::unique_ptr<LibusbLink>> LibusbLink::open(std::shared_ptr<UsbContext> /*context*/,
                                                     const UsbOpenSpec& /*spec*/, std::string name) {
  return not_built("failed to open " + name);
}
LibusbLink::LibusbLink(std::shared_ptr<UsbContext> context, libusb_device_handle* handle, std::optional<int> claimed,
                       std::chrono::milliseconds timeout, std::string name)
    : context_{std::move(context)}, handle_{handle}, claimed_{claimed}, timeout_{timeout}, name_{std::move(name)} {}
LibusbLink::~LibusbLink() {
  // Nothing was opened; named so that clang's -Wunused-private-field sees the real link's fields.
  static_cast<void>(handle_);
  static_cast<void>(timeout_);
}
Error LibusbLink::transfer_error(const char* operation, int /*rc*/) {
  return not_built(std::string("failed to ") + operation + " " + name_);
}
Status LibusbLink::control_out(const ControlSetup& /*setup*/, std::span<const std::uint8_t> /*data*/) {
  return transfer_error("send a control transfer to", 0);
}
Result<Bytes> LibusbLink::control_in(const ControlSetup& /*setup*/, std::uint16_t /*length*/) {
  return transfer_error("read a control transfer from", 0);
}

}  // namespace ae::controller
