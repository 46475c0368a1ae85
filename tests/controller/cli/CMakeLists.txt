# SPDX-License-Identifier: GPL-2.0-or-later
ae_add_test(ctl_cli_test SOURCES ctl_cli_test.cpp DEPS ae::firmware_iface)
target_compile_definitions(ctl_cli_test PRIVATE AE_BUILD_BIN_DIR="${PROJECT_BINARY_DIR}/bin")
if(TARGET edutainerctl)
  add_dependencies(ctl_cli_test edutainerctl)
endif()
