# SPDX-License-Identifier: GPL-2.0-or-later
ae_add_test(app_light_sets_test SOURCES light_sets_test.cpp DEPS ae::app)
