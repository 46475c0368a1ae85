# SPDX-License-Identifier: GPL-2.0-or-later
# edutainer-sim: virtual devices for people and tests (a Modbus slave today).
if(NOT TARGET modbus::modbus)
  return()  # edutainer-sim is a Modbus slave today: needs AE_WITH_MODBUS
endif()
ae_add_executable(edutainer-sim
  SOURCES main.cpp
  DEPS ae::sim_devices CLI11::CLI11
)
