# SPDX-License-Identifier: GPL-2.0-or-later
ae_add_test(ctl_writer_test SOURCES ctl_writer_test.cpp DEPS ae::devices)
ae_add_test(ctl_address_test SOURCES ctl_address_test.cpp DEPS ae::devices)
ae_add_test(ctl_catalogue_test SOURCES ctl_catalogue_test.cpp DEPS ae::devices)
ae_add_test(ctl_drivers_test SOURCES ctl_drivers_test.cpp DEPS ae::devices tomlplusplus::tomlplusplus)
ae_add_test(ctl_button_test SOURCES ctl_button_test.cpp DEPS ae::devices)
