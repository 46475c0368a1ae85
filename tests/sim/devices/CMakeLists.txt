# SPDX-License-Identifier: GPL-2.0-or-later
# LABELS must be non-empty: with an empty value gtest_discover_tests takes ENVIRONMENT as a label.
ae_add_test(simdev_hid_test SOURCES simdev_hid_test.cpp DEPS ae::sim_devices LABELS sim TIMEOUT 60)
ae_add_test(simdev_udmx_test SOURCES simdev_udmx_test.cpp DEPS ae::sim_devices LABELS sim TIMEOUT 60)
# The firmware encoders against the emulators' independent parsing.
ae_add_test(simdev_crosscheck_test SOURCES simdev_crosscheck_test.cpp DEPS ae::sim_devices LABELS sim TIMEOUT 60)
ae_add_test(simdev_modbus_test SOURCES simdev_modbus_test.cpp DEPS ae::sim_devices LABELS sim TIMEOUT 60)
# Finding and listing Modbus maps through the one config reader.
ae_add_test(sim_map_library_test SOURCES sim_map_library_test.cpp DEPS ae::sim_devices LABELS sim TIMEOUT 60)
