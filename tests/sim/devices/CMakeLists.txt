# SPDX-License-Identifier: GPL-2.0-or-later
# LABELS must be non-empty: with an empty value gtest_discover_tests takes ENVIRONMENT as a label.
# The ENVIRONMENT list of ae_add_test reaches CTest split at its semicolons (only AE_SHARED_DATA
# survives), so the paths these tests need are compiled in as well; the env vars win when set.
ae_add_test(simdev_hid_test SOURCES simdev_hid_test.cpp DEPS ae::sim_devices LABELS sim TIMEOUT 60)
ae_add_test(simdev_udmx_test SOURCES simdev_udmx_test.cpp DEPS ae::sim_devices LABELS sim TIMEOUT 60)
# The firmware encoders against the emulators' independent parsing.
ae_add_test(simdev_crosscheck_test SOURCES simdev_crosscheck_test.cpp DEPS ae::sim_devices LABELS sim TIMEOUT 60)
ae_add_test(simdev_modbus_test SOURCES simdev_modbus_test.cpp DEPS ae::sim_devices LABELS sim TIMEOUT 60)
target_compile_definitions(simdev_modbus_test PRIVATE "AE_TEST_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\"")
# Finding and listing Modbus maps through the one config reader.
ae_add_test(sim_map_library_test SOURCES sim_map_library_test.cpp DEPS ae::sim_devices LABELS sim TIMEOUT 60)
