# SPDX-License-Identifier: GPL-2.0-or-later
# Stateful device emulators behind the link interfaces (house rule R9). No third-party library:
# the Modbus slave that serves them to real masters is sim/server.
ae_add_module(sim_devices
  SOURCES
    blink1_emulator.cpp
    blinkstick_emulator.cpp
    blynclight_emulator.cpp
    delcom_emulator.cpp
    kuando_emulator.cpp
    luxafor_emulator.cpp
    udmx_emulator.cpp
    edutainer_lamp_emulator.cpp
    light_log.cpp
    map_library.cpp
    modbus_device.cpp
    modbus_dimmer_emulator.cpp
  DEPS ae::firmware_iface ae::common_clock ae::device_configs)
