# SPDX-License-Identifier: GPL-2.0-or-later
ae_add_module(test_support HEADER_ONLY DEPS GTest::gtest GTest::gmock)
ae_add_present_subdirectories(support firmware_iface common optics pipeline sim controller daemon fuzz scripts)
if(AE_BUILD_BENCH)
  ae_add_present_subdirectories(bench)
endif()
