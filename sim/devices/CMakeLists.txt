# SPDX-License-Identifier: GPL-2.0-or-later
# Stateful device emulators behind the link interfaces (house rule R9), and the libmodbus slave
# that serves an emulated Modbus unit to real masters (edutainer-sim modbus).
ae_add_module(sim_devices
  SOURCES
    blink1_emulator.cpp
    blinkstick_emulator.cpp
    blynclight_emulator.cpp
    delcom_emulator.cpp
    kuando_emulator.cpp
    luxafor_emulator.cpp
    udmx_emulator.cpp
    modbus_device.cpp
    modbus_dimmer_emulator.cpp
    modbus_slave.cpp
    light_log.cpp
    edutainer_lamp_emulator.cpp
    map_library.cpp
    modbus_sim.cpp
  DEPS ae::firmware_iface
  PRIVATE_DEPS modbus::modbus
)
# The source tree's maps, the last fallback of resolve_maps_dir().
set_source_files_properties(map_library.cpp PROPERTIES
  COMPILE_DEFINITIONS "AE_SOURCE_CONFIG_DIR=\"${PROJECT_SOURCE_DIR}/configs/devices\"")
