# SPDX-License-Identifier: GPL-2.0-or-later
ae_add_test(ctl_cli_test SOURCES ctl_cli_test.cpp DEPS ae::firmware_iface)
if(TARGET edutainerctl)
  add_dependencies(ctl_cli_test edutainerctl)
endif()
