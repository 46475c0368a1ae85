// SPDX-License-Identifier: GPL-2.0-or-later
// The HID transport in a build without hidapi (AE_WITH_HIDAPI=OFF): the same API, where every
// call that would reach a device fails with one clear message. Modbus and libusb lights still work.
#include "controller/transport/hidapi_link.h"

namespace ae::controller {

namespace {

Error not_built(const std::string& what) {
  return fail(what + ": this build has no HID transport (configured with AE_WITH_HIDAPI=OFF)");
}

}  // namespace

struct HidapiLink::Handle {};

Status hidapi_init() { return not_built("failed to initialise hidapi"); }

Result<std::vector<HidDeviceInfo>> hid_enumerate_devices(std::span<const UsbId> /*filter*/) {
  return not_built("failed to enumerate HID devices");
}

std::string presence_key(const HidDeviceInfo& d) {
  std::string key = to_string(d.id) + "/" + d.serial;
  if (d.serial.empty()) key += "#" + std::to_string(d.interface_number);
  return key;
}

Result<std::vector<std::string>> hid_presence_keys(std::span<const UsbId> /*filter*/) {
  return not_built("failed to enumerate HID devices");
}

Result<std::unique_ptr<HidapiLink>> HidapiLink::open(const HidOpenSpec& /*spec*/, std::string name) {
  return not_built("failed to open " + name);
}

HidapiLink::HidapiLink(std::unique_ptr<Handle> handle, HidDeviceInfo info, std::string name)
    : handle_{std::move(handle)}, info_{std::move(info)}, name_{std::move(name)} {}
HidapiLink::~HidapiLink() = default;

Error HidapiLink::io_error(const char* operation, int /*err*/) {
  return not_built(std::string("failed to ") + operation + " " + name_);
}
Status HidapiLink::send_feature(std::span<const std::uint8_t> /*report*/) {
  return io_error("send a feature report to", 0);
}
Result<Bytes> HidapiLink::get_feature(std::uint8_t /*id*/, std::size_t /*size*/) {
  return io_error("read a feature report from", 0);
}
Status HidapiLink::send_output(std::span<const std::uint8_t> /*report*/) {
  return io_error("send an output report to", 0);
}
Result<Bytes> HidapiLink::read_input(std::size_t /*size*/, std::chrono::milliseconds /*timeout*/) {
  return io_error("read an input report from", 0);
}

}  // namespace ae::controller
