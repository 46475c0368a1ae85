# SPDX-License-Identifier: GPL-2.0-or-later
# edutainer-sim's commands in process, and the executable against mbpoll, pymodbus and socat
# (each skips when its peer is missing).
if(NOT TARGET ae_sim_cli)
  return()
endif()
ae_add_test(simcli_commands_test SOURCES simcli_commands_test.cpp DEPS ae::sim_cli LABELS sim TIMEOUT 60)
ae_add_test(simdev_cli_test SOURCES simdev_cli_test.cpp DEPS nlohmann_json::nlohmann_json LABELS sim TIMEOUT 120)
add_dependencies(simdev_cli_test edutainer-sim)
