# SPDX-License-Identifier: GPL-2.0-or-later
# The device model: addresses, catalogue, drivers (encoder + link), registry, per-device writer.
ae_add_module(devices
  SOURCES
    address.cpp
    backoff.cpp
    writer.cpp
    writer_thread.cpp
    light.cpp
  DEPS ae::transport ae::firmware_iface Threads::Threads)
