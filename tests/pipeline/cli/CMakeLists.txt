# SPDX-License-Identifier: GPL-2.0-or-later
# End-to-end tests of the executables, run as a user runs them.
ae_add_test(cli_print2d_test SOURCES print2d_cli_test.cpp DEPS nlohmann_json::nlohmann_json TIMEOUT 600)
add_dependencies(cli_print2d_test edutainer)
