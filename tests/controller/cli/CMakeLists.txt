# SPDX-License-Identifier: GPL-2.0-or-later
ae_add_test(ctl_cli_test SOURCES ctl_cli_test.cpp DEPS ae::firmware_iface)
if(TARGET edutainerctl)
  add_dependencies(ctl_cli_test edutainerctl)
endif()
ae_add_test(ctl_commands_test SOURCES ctl_commands_test.cpp DEPS ae::ctl_commands)
target_compile_definitions(ctl_commands_test PRIVATE AE_REPO_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../..")
