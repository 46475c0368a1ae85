# SPDX-License-Identifier: GPL-2.0-or-later
# The device model: addresses, catalogue, drivers (encoder + link), registry, per-device writer.
ae_add_module(devices
  SOURCES
    address.cpp
    backoff.cpp
    catalogue.cpp
    drivers_hid.cpp
    drivers_other.cpp
    light.cpp
    recording_links.cpp
    registry.cpp
    system_links.cpp
    udev_rules.cpp
    writer.cpp
    writer_thread.cpp
  DEPS ae::transport ae::firmware_iface Threads::Threads)
target_compile_definitions(ae_devices PRIVATE AE_SOURCE_DEVICES_DIR="${PROJECT_SOURCE_DIR}/configs/devices")
