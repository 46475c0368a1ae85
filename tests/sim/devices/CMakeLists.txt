# SPDX-License-Identifier: GPL-2.0-or-later
# LABELS must be non-empty: with an empty value gtest_discover_tests takes ENVIRONMENT as a label.
ae_add_test(simdev_hid_test SOURCES simdev_hid_test.cpp DEPS ae::sim_devices LABELS sim TIMEOUT 60)
ae_add_test(simdev_udmx_test SOURCES simdev_udmx_test.cpp DEPS ae::sim_devices LABELS sim TIMEOUT 60)
# The firmware encoders against the emulators' independent parsing.
ae_add_test(simdev_crosscheck_test SOURCES simdev_crosscheck_test.cpp DEPS ae::sim_devices LABELS sim TIMEOUT 60)

if(NOT TARGET modbus::modbus)
  return()  # the slave, edutainer-sim and their tests need AE_WITH_MODBUS
endif()
ae_add_test(simdev_modbus_test SOURCES simdev_modbus_test.cpp DEPS ae::sim_devices modbus::modbus Threads::Threads LABELS sim TIMEOUT 60)
# edutainer-sim against mbpoll, pymodbus and socat (each skips when its peer is missing).
ae_add_test(simdev_cli_test SOURCES simdev_cli_test.cpp DEPS nlohmann_json::nlohmann_json LABELS sim TIMEOUT 120)
if(TARGET edutainer-sim)
  add_dependencies(simdev_cli_test edutainer-sim)
endif()
