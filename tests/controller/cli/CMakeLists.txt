# SPDX-License-Identifier: GPL-2.0-or-later
ae_add_test(ctl_cli_test SOURCES ctl_cli_test.cpp DEPS ae::firmware_iface)
target_compile_definitions(ctl_cli_test PRIVATE AE_BUILD_BIN_DIR="${PROJECT_BINARY_DIR}/bin")
if(TARGET edutainerctl)
  add_dependencies(ctl_cli_test edutainerctl)
endif()
ae_add_test(ctl_commands_test SOURCES ctl_commands_test.cpp DEPS ae::ctl_commands)
target_compile_definitions(ctl_commands_test PRIVATE AE_REPO_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../..")
