# SPDX-License-Identifier: GPL-2.0-or-later
ae_add_test(simdev_hid_test SOURCES simdev_hid_test.cpp DEPS ae::sim_devices TIMEOUT 60)
ae_add_test(simdev_udmx_test SOURCES simdev_udmx_test.cpp DEPS ae::sim_devices TIMEOUT 60)
ae_add_test(simdev_modbus_test SOURCES simdev_modbus_test.cpp DEPS ae::sim_devices modbus::modbus Threads::Threads TIMEOUT 60)
