# SPDX-License-Identifier: GPL-2.0-or-later
ae_add_test(common_clock_test SOURCES clock_test.cpp DEPS ae::common_clock)
