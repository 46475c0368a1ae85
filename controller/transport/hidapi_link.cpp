// SPDX-License-Identifier: GPL-2.0-or-later
#include "controller/transport/hidapi_link.h"

#include <hidapi/hidapi.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <climits>
#include <mutex>

#include "controller/transport/transport_errors.h"

namespace ae::controller {

namespace {

// Serials and product strings of the supported lights are ASCII; anything wider becomes '?'.
std::string narrow(const wchar_t* text) {
  std::string out;
  if (text == nullptr) return out;
  for (; *text != L'\0'; ++text) out.push_back(*text >= 0 && *text < 0x80 ? char(*text) : '?');
  return out;
}

HidDeviceInfo to_info(const hid_device_info& d) {
  HidDeviceInfo info;
  info.id = {d.vendor_id, d.product_id};
  info.serial = narrow(d.serial_number);
  info.path = d.path != nullptr ? d.path : "";
  info.manufacturer = narrow(d.manufacturer_string);
  info.product = narrow(d.product_string);
  info.release = d.release_number;
  info.usage_page = d.usage_page;
  info.usage = d.usage;
  info.interface_number = d.interface_number;
  info.accessible = !info.path.empty() && ::access(info.path.c_str(), R_OK | W_OK) == 0;
  return info;
}

std::string describe(const HidOpenSpec& spec) {
  std::string s = to_string(spec.id);
  if (spec.serial) s += " serial " + *spec.serial;
  return s;
}

}  // namespace

struct HidapiLink::Handle {
  hid_device* dev = nullptr;
  ~Handle() {
    if (dev != nullptr) hid_close(dev);
  }
};

Status hidapi_init() {
  static std::once_flag once;
  static int rc = 0;
  std::call_once(once, [] { rc = hid_init(); });
  if (rc != 0) return fail("failed to initialise hidapi: " + narrow(hid_error(nullptr)));
  return ok();
}

Result<std::vector<HidDeviceInfo>> hid_enumerate_devices(std::span<const UsbId> filter) {
  AE_TRY(hidapi_init(), "failed to enumerate hid devices");
  std::vector<HidDeviceInfo> out;
  hid_device_info* list = hid_enumerate(0, 0);
  for (const hid_device_info* d = list; d != nullptr; d = d->next) {
    const UsbId id{d->vendor_id, d->product_id};
    if (!filter.empty() && std::find(filter.begin(), filter.end(), id) == filter.end()) continue;
    out.push_back(to_info(*d));
  }
  hid_free_enumeration(list);
  return out;
}

std::string presence_key(const HidDeviceInfo& d) {
  std::string key = to_string(d.id) + "/" + d.serial;
  if (d.serial.empty()) key += "#" + std::to_string(d.interface_number);
  return key;
}

Result<std::vector<std::string>> hid_presence_keys(std::span<const UsbId> filter) {
  auto devices = hid_enumerate_devices(filter);
  if (!devices) return devices.error();
  std::vector<std::string> keys;
  for (const auto& d : *devices) {
    std::string key = presence_key(d);
    if (std::find(keys.begin(), keys.end(), key) == keys.end()) keys.push_back(std::move(key));
  }
  return keys;
}

Result<std::unique_ptr<HidapiLink>> HidapiLink::open(const HidOpenSpec& spec, std::string name) {
  const std::string what = "failed to open " + name;
  const UsbId filter[] = {spec.id};
  auto found = hid_enumerate_devices(filter);
  if (!found) return found.error().context(what);
  const HidDeviceInfo* match = nullptr;
  for (const auto& d : *found) {
    if (spec.serial && d.serial != *spec.serial) continue;
    if (spec.usage_page && d.usage_page != *spec.usage_page) continue;
    if (spec.path && d.path != *spec.path) continue;
    match = &d;
    break;
  }
  if (match == nullptr)
    return fail(ErrorKind::not_found, what + ": no hid device " + describe(spec) + " is connected");
  auto handle = std::make_unique<Handle>();
  errno = 0;
  handle->dev = hid_open_path(match->path.c_str());
  if (handle->dev == nullptr) {
    const int err = errno;
    return hid_io_error("open", name + " (" + match->path + ")", err, narrow(hid_error(nullptr)));
  }
  return std::unique_ptr<HidapiLink>(new HidapiLink(std::move(handle), *match, std::move(name)));
}

HidapiLink::HidapiLink(std::unique_ptr<Handle> handle, HidDeviceInfo info, std::string name)
    : handle_{std::move(handle)}, info_{std::move(info)}, name_{std::move(name)} {}

HidapiLink::~HidapiLink() = default;

Error HidapiLink::io_error(const char* operation, int err) {
  return hid_io_error(operation, name_, err, narrow(hid_error(handle_->dev)));
}

Status HidapiLink::send_feature(std::span<const std::uint8_t> report) {
  errno = 0;
  if (hid_send_feature_report(handle_->dev, report.data(), report.size()) < 0)
    return io_error("send feature report to", errno);
  return ok();
}

Result<Bytes> HidapiLink::get_feature(std::uint8_t id, std::size_t size) {
  Bytes buffer(std::max<std::size_t>(size, 1), 0);
  buffer[0] = id;
  errno = 0;
  const int n = hid_get_feature_report(handle_->dev, buffer.data(), buffer.size());
  if (n < 0) return io_error("get feature report from", errno);
  buffer.resize(std::size_t(n));
  return buffer;
}

Status HidapiLink::send_output(std::span<const std::uint8_t> report) {
  errno = 0;
  const int n = hid_write(handle_->dev, report.data(), report.size());
  if (n < 0) return io_error("send output report to", errno);
  return ok();
}

Result<Bytes> HidapiLink::read_input(std::size_t size, std::chrono::milliseconds timeout) {
  Bytes buffer(size, 0);
  const auto ms = int(std::clamp<std::chrono::milliseconds::rep>(timeout.count(), 0, INT_MAX));
  errno = 0;
  const int n = hid_read_timeout(handle_->dev, buffer.data(), buffer.size(), ms);
  if (n < 0) return io_error("read input report from", errno);
  buffer.resize(std::size_t(n));
  return buffer;
}

}  // namespace ae::controller
