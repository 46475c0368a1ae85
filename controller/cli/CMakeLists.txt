# SPDX-License-Identifier: GPL-2.0-or-later
# edutainerctl: the bring-up CLI. The subcommands (commands.cpp) are a library so tests call
# run_*() directly; the executable is only argument parsing over it.
ae_add_module(ctl_commands SOURCES commands.cpp DEPS ae::devices ae::common)
ae_add_executable(edutainerctl
  SOURCES edutainerctl.cpp
  DEPS ae::ctl_commands CLI11::CLI11)
