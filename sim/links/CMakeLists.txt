# SPDX-License-Identifier: GPL-2.0-or-later
# EmulatorLinks: the controller's LinkProvider over the sim/devices emulators (in process).
# At the top of sim: it depends on controller/devices, which sim/devices may not.
ae_add_module(sim_links SOURCES emulator_links.cpp DEPS ae::devices ae::sim_devices)
