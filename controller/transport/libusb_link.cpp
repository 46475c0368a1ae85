// SPDX-License-Identifier: GPL-2.0-or-later
#include "controller/transport/libusb_link.h"

#include <libusb-1.0/libusb.h>

#include <algorithm>

namespace ae::controller {

namespace {

std::string read_string(libusb_device_handle* h, std::uint8_t index) {
  if (index == 0) return {};
  unsigned char buf[128] = {};
  const int n = libusb_get_string_descriptor_ascii(h, index, buf, sizeof buf);
  if (n <= 0) return {};
  return std::string(buf, buf + n);
}

bool wanted(std::span<const UsbId> filter, UsbId id) {
  return filter.empty() || std::find(filter.begin(), filter.end(), id) != filter.end();
}

int LIBUSB_CALL on_hotplug(libusb_context* /*ctx*/, libusb_device* dev, libusb_hotplug_event event, void* self) {
  // Kept tiny (devices.md §5): record and return; opening happens on the owner's worker.
  libusb_device_descriptor desc{};
  if (libusb_get_device_descriptor(dev, &desc) != 0) return 0;
  static_cast<UsbContext*>(self)->record(
      {event == LIBUSB_HOTPLUG_EVENT_DEVICE_ARRIVED ? UsbPresenceEvent::Kind::arrived : UsbPresenceEvent::Kind::left,
       {desc.idVendor, desc.idProduct}, libusb_get_bus_number(dev), libusb_get_device_address(dev)});
  return 0;
}

}  // namespace

ErrorKind libusb_error_kind(int rc) {
  switch (rc) {
    case LIBUSB_ERROR_NO_DEVICE: return ErrorKind::device_gone;
    case LIBUSB_ERROR_NOT_FOUND: return ErrorKind::not_found;
    case LIBUSB_ERROR_TIMEOUT: return ErrorKind::timeout;
    case LIBUSB_ERROR_IO: case LIBUSB_ERROR_OVERFLOW: return ErrorKind::io;
    default: return ErrorKind::failed;
  }
}

std::string libusb_reason(int rc) {
  std::string reason;
  switch (rc) {
    case LIBUSB_ERROR_NO_DEVICE: reason = "device gone"; break;
    case LIBUSB_ERROR_ACCESS: reason = "permission denied"; break;
    case LIBUSB_ERROR_TIMEOUT: reason = "timed out"; break;
    case LIBUSB_ERROR_PIPE: reason = "request rejected by the device"; break;
    case LIBUSB_ERROR_BUSY: reason = "device busy"; break;
    case LIBUSB_ERROR_NOT_FOUND: reason = "not found"; break;
    case LIBUSB_ERROR_OVERFLOW: reason = "reply too long"; break;
    case LIBUSB_ERROR_IO: reason = "input/output error"; break;
    default: reason = libusb_strerror(rc); break;
  }
  return reason + " (" + libusb_error_name(rc) + ")";
}

// ---- context ---------------------------------------------------------------------------------

Result<std::shared_ptr<UsbContext>> UsbContext::create() {
  std::shared_ptr<UsbContext> self(new UsbContext());
  const int rc = libusb_init(&self->ctx_);
  if (rc != 0) return fail("failed to initialise libusb: " + libusb_reason(rc));
  return self;
}

UsbContext::~UsbContext() {
  for (const int handle : callbacks_) libusb_hotplug_deregister_callback(ctx_, handle);
  if (ctx_ != nullptr) libusb_exit(ctx_);
}

Result<std::vector<UsbDeviceInfo>> UsbContext::enumerate(std::span<const UsbId> filter) {
  libusb_device** list = nullptr;
  const ssize_t n = libusb_get_device_list(ctx_, &list);
  if (n < 0) return fail("failed to enumerate usb devices: " + libusb_reason(int(n)));
  std::vector<UsbDeviceInfo> out;
  for (ssize_t i = 0; i < n; ++i) {
    libusb_device_descriptor desc{};
    if (libusb_get_device_descriptor(list[i], &desc) != 0) continue;
    const UsbId id{desc.idVendor, desc.idProduct};
    if (!wanted(filter, id)) continue;
    UsbDeviceInfo info;
    info.id = id;
    info.bus = libusb_get_bus_number(list[i]);
    info.address = libusb_get_device_address(list[i]);
    libusb_device_handle* h = nullptr;
    const int rc = libusb_open(list[i], &h);
    if (rc == 0) {
      info.serial = read_string(h, desc.iSerialNumber);
      info.manufacturer = read_string(h, desc.iManufacturer);
      info.product = read_string(h, desc.iProduct);
      libusb_close(h);
    } else {
      info.accessible = rc != LIBUSB_ERROR_ACCESS;
    }
    out.push_back(std::move(info));
  }
  libusb_free_device_list(list, 1);
  return out;
}

bool UsbContext::hotplug_supported() const { return libusb_has_capability(LIBUSB_CAP_HAS_HOTPLUG) != 0; }

void UsbContext::record(const UsbPresenceEvent& event) {
  const std::lock_guard lock{events_mutex_};
  events_.push_back(event);
}

Status UsbContext::watch(std::span<const UsbId> ids) {
  if (!hotplug_supported()) return fail("failed to watch usb devices: libusb has no hot-plug support here");
  for (const UsbId id : ids) {
    libusb_hotplug_callback_handle handle = 0;
    const int rc = libusb_hotplug_register_callback(
        ctx_, LIBUSB_HOTPLUG_EVENT_DEVICE_ARRIVED | LIBUSB_HOTPLUG_EVENT_DEVICE_LEFT, LIBUSB_HOTPLUG_ENUMERATE,
        id.vid, id.pid, LIBUSB_HOTPLUG_MATCH_ANY, &on_hotplug, this, &handle);
    if (rc != LIBUSB_SUCCESS)
      return fail("failed to watch usb devices " + to_string(id) + ": " + libusb_reason(rc));
    callbacks_.push_back(handle);
  }
  return ok();
}

std::vector<UsbPresenceEvent> UsbContext::poll(std::chrono::milliseconds timeout) {
  timeval tv{};
  tv.tv_sec = static_cast<time_t>(timeout.count() / 1000);
  tv.tv_usec = static_cast<suseconds_t>((timeout.count() % 1000) * 1000);
  (void)libusb_handle_events_timeout_completed(ctx_, &tv, nullptr);
  const std::lock_guard lock{events_mutex_};
  return std::exchange(events_, {});
}

// ---- link ------------------------------------------------------------------------------------

Result<std::unique_ptr<LibusbLink>> LibusbLink::open(std::shared_ptr<UsbContext> context, const UsbOpenSpec& spec,
                                                     std::string name) {
  const std::string what = "failed to open " + name;
  libusb_device** list = nullptr;
  const ssize_t n = libusb_get_device_list(context->raw(), &list);
  if (n < 0) return fail(what + ": " + libusb_reason(int(n)));
  libusb_device_handle* found = nullptr;
  int last_rc = 0;
  for (ssize_t i = 0; i < n && found == nullptr; ++i) {
    libusb_device_descriptor desc{};
    if (libusb_get_device_descriptor(list[i], &desc) != 0) continue;
    if (desc.idVendor != spec.id.vid || desc.idProduct != spec.id.pid) continue;
    libusb_device_handle* h = nullptr;
    last_rc = libusb_open(list[i], &h);
    if (last_rc != 0) continue;
    if (spec.serial && read_string(h, desc.iSerialNumber) != *spec.serial) {
      libusb_close(h);
      continue;
    }
    found = h;
  }
  libusb_free_device_list(list, 1);
  if (found == nullptr) {
    if (last_rc != 0) return fail(what + ": " + libusb_reason(last_rc));
    return fail(ErrorKind::not_found, what + ": no usb device " + to_string(spec.id) + (spec.serial ? " serial " + *spec.serial : "") +
                " is connected");
  }
  if (spec.claim_interface) {
    (void)libusb_set_auto_detach_kernel_driver(found, 1);
    const int rc = libusb_claim_interface(found, *spec.claim_interface);
    if (rc != 0) {
      libusb_close(found);
      return fail(what + ": failed to claim interface " + std::to_string(*spec.claim_interface) + ": " +
                  libusb_reason(rc));
    }
  }
  return std::unique_ptr<LibusbLink>(
      new LibusbLink(std::move(context), found, spec.claim_interface, spec.timeout, std::move(name)));
}

LibusbLink::LibusbLink(std::shared_ptr<UsbContext> context, libusb_device_handle* handle, std::optional<int> claimed,
                       std::chrono::milliseconds timeout, std::string name)
    : context_{std::move(context)}, handle_{handle}, claimed_{claimed}, timeout_{timeout}, name_{std::move(name)} {}

LibusbLink::~LibusbLink() {
  if (claimed_) (void)libusb_release_interface(handle_, *claimed_);
  libusb_close(handle_);  // also after DEVICE_LEFT (devices.md §5)
}

Error LibusbLink::transfer_error(const char* operation, int rc) {
  return fail(libusb_error_kind(rc), std::string("failed to ") + operation + " " + name_ + ": " + libusb_reason(rc));
}

Status LibusbLink::control_out(const ControlSetup& setup, std::span<const std::uint8_t> data) {
  // libusb takes a non-const buffer for both directions; copy rather than cast away const.
  Bytes buffer(data.begin(), data.end());
  const int rc = libusb_control_transfer(handle_, setup.request_type, setup.request, setup.value, setup.index,
                                         buffer.data(), std::uint16_t(buffer.size()),
                                         static_cast<unsigned>(timeout_.count()));
  if (rc < 0) return transfer_error("send control transfer to", rc);
  return ok();
}

Result<Bytes> LibusbLink::control_in(const ControlSetup& setup, std::uint16_t length) {
  Bytes buffer(length, 0);
  const int rc = libusb_control_transfer(handle_, setup.request_type, setup.request, setup.value, setup.index,
                                         buffer.data(), length, static_cast<unsigned>(timeout_.count()));
  if (rc < 0) return transfer_error("read control transfer from", rc);
  buffer.resize(std::size_t(rc));
  return buffer;
}

}  // namespace ae::controller
