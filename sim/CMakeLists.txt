# SPDX-License-Identifier: GPL-2.0-or-later
# Virtual devices that speak the real bytes (devices), the Modbus slave serving them (server), the
# emulator LinkProvider for the controller (links), and `edutainer-sim` (cli).
if(AE_BUILD_SIM)
  ae_add_present_subdirectories(devices server links cli)
endif()
