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
  DEPS ae::transport ae::firmware_iface ae::device_configs Threads::Threads)
