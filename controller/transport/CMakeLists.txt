# SPDX-License-Identifier: GPL-2.0-or-later
# The real transports: the only code that includes hidapi, libusb or libmodbus.
ae_add_module(transport
  SOURCES
    transport_errors.cpp
    presence_tracker.cpp
    hidapi_link.cpp
    libusb_link.cpp
    libmodbus_link.cpp
  DEPS ae::firmware_iface ae::common_clock
  PRIVATE_DEPS hidapi::hidraw libusb::libusb modbus::modbus)
