# SPDX-License-Identifier: GPL-2.0-or-later
ae_add_test(common_parallel_test SOURCES parallel_for_test.cpp DEPS ae::common_parallel)
