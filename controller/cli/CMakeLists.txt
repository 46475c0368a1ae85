# SPDX-License-Identifier: GPL-2.0-or-later
# edutainerctl: the bring-up CLI. The subcommands (commands.cpp) are a library so tests call
# run_*() directly; the executable is only argument parsing over it. The daemon commands
# (daemon_commands.cpp) speak edutainerd's HTTP API; without AE_WITH_HTTP they say so and exit 1.
ae_add_module(ctl_commands SOURCES commands.cpp DEPS ae::devices ae::common)
if(AE_WITH_HTTP)
  ae_add_module(ctl_daemon_commands SOURCES daemon_commands.cpp daemon_client.cpp
    DEPS ae::common ae::common_files nlohmann_json::nlohmann_json PRIVATE_DEPS httplib::httplib)
else()
  ae_add_module(ctl_daemon_commands SOURCES daemon_commands.cpp daemon_client_disabled.cpp
    DEPS ae::common ae::common_files nlohmann_json::nlohmann_json)
endif()
ae_add_executable(edutainerctl
  SOURCES edutainerctl.cpp
  DEPS ae::ctl_commands ae::ctl_daemon_commands CLI11::CLI11)
