# SPDX-License-Identifier: GPL-2.0-or-later
ae_add_test(show_test SOURCES show_file_test.cpp engine_test.cpp safety_test.cpp time_test.cpp DEPS ae::show LABELS daemon)
