# SPDX-License-Identifier: GPL-2.0-or-later
# edutainer-sim: virtual devices for people and tests (a Modbus slave today).
ae_add_executable(edutainer-sim
  SOURCES main.cpp
  DEPS ae::sim_devices CLI11::CLI11
)
