# SPDX-License-Identifier: GPL-2.0-or-later
# The Modbus slave (TCP on its own poll loop, RTU through libmodbus) and the edutainer-sim modbus
# run loop. The one sim folder that may include libmodbus (docs/architecture.md).
if(NOT TARGET modbus::modbus)
  return()  # the RTU slave needs libmodbus: AE_WITH_MODBUS
endif()
ae_add_module(sim_server
  SOURCES modbus_pdu.cpp modbus_slave.cpp modbus_sim.cpp
  DEPS ae::sim_devices
  PRIVATE_DEPS modbus::modbus)
