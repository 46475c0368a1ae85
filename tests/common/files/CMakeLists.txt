# SPDX-License-Identifier: GPL-2.0-or-later
ae_add_test(common_files_test SOURCES read_file_test.cpp DEPS ae::common_files)
