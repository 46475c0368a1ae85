# SPDX-License-Identifier: GPL-2.0-or-later
ae_add_test(simdev_hid_test SOURCES simdev_hid_test.cpp DEPS ae::sim_devices TIMEOUT 60)
