# SPDX-License-Identifier: GPL-2.0-or-later
# Protocol tests: byte vectors written by hand from docs/reference/devices.md and
# docs/protocols/edutainer-lamp.md (house rule R3). They link ae_firmware_iface only (R14).
foreach(family blink1 blinkstick luxafor kuando embrava delcom udmx edutainer_lamp modbus_map config)
  ae_add_test(fw_${family}_protocol_test
    SOURCES ${family}_protocol_test.cpp
    DEPS ae::firmware_iface
    LABELS firmware_iface
    TIMEOUT 60)
endforeach()
