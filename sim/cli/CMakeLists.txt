# SPDX-License-Identifier: GPL-2.0-or-later
# edutainer-sim: virtual devices for people and tests (a Modbus slave today). The commands are a
# library (ae_sim_cli) so tests call them in process; main.cpp only parses arguments.
if(NOT TARGET ae_sim_server)
  return()  # edutainer-sim is a Modbus slave today: needs AE_WITH_MODBUS
endif()
ae_add_module(sim_cli SOURCES commands.cpp DEPS ae::sim_server ae::common)
ae_add_executable(edutainer-sim
  SOURCES main.cpp
  DEPS ae::sim_cli CLI11::CLI11
)
