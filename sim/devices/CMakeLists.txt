# SPDX-License-Identifier: GPL-2.0-or-later
# Stateful device emulators behind the link interfaces (house rule R9), and the libmodbus slave
# that serves an emulated Modbus unit to real masters (edutainer-sim modbus).
set(_ae_sim_devices_sources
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
  modbus_dimmer_emulator.cpp)
# The libmodbus slave and the edutainer-sim loop only with AE_WITH_MODBUS (modbus::modbus).
if(TARGET modbus::modbus)
  list(APPEND _ae_sim_devices_sources modbus_slave.cpp modbus_sim.cpp)
  ae_add_module(sim_devices SOURCES ${_ae_sim_devices_sources} DEPS ae::firmware_iface ae::device_configs PRIVATE_DEPS modbus::modbus)
else()
  ae_add_module(sim_devices SOURCES ${_ae_sim_devices_sources} DEPS ae::firmware_iface ae::device_configs)
endif()
