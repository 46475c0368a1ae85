# SPDX-License-Identifier: GPL-2.0-or-later
ae_add_test(fw_core_bytes_test SOURCES bytes_test.cpp DEPS ae::firmware_iface)
# take() must not throw in any build; the assert on an overflow is for debug builds, so the
# overflow test runs with NDEBUG to see the release behaviour.
target_compile_definitions(fw_core_bytes_test PRIVATE NDEBUG)
