# SPDX-License-Identifier: GPL-2.0-or-later
# End-to-end tests of the executables, run as a user runs them.
ae_add_test(cli_print2d_test SOURCES print2d_cli_test.cpp DEPS nlohmann_json::nlohmann_json opencv::imgcodecs ae::optics TIMEOUT 600)
add_dependencies(cli_print2d_test edutainer)
ae_add_test(cli_commands_test SOURCES commands_test.cpp DEPS ae::edutainer_cli)
# Recipe numbers and the flags that set them, refused before any work (exit 2, FILE:LINE:COL).
ae_add_test(cli_recipe_test SOURCES recipe_cli_test.cpp TIMEOUT 120)
add_dependencies(cli_recipe_test edutainer)
# `edutainer plan` and ink = "auto" as functions, on three small spheres (72 dpi, CPU renderer).
ae_add_test(cli_plan_command_test SOURCES plan_command_test.cpp DEPS ae::edutainer_cli nlohmann_json::nlohmann_json)
# verify --light-log on a real edutainer-sim log (driven by mbpoll) and on hostile logs.
ae_add_test(cli_verify_light_log_test SOURCES verify_light_log_cli_test.cpp TIMEOUT 120 LABELS slow)
add_dependencies(cli_verify_light_log_test edutainer edutainer-sim)
# `edutainer unfold` end to end (icosphere, open mesh, too large a face) and hostile flags and mesh
# paths, exit 2 before any work (some 25 runs of the binary).
ae_add_test(cli_unfold_test SOURCES unfold_cli_test.cpp DEPS nlohmann_json::nlohmann_json TIMEOUT 120 LABELS slow)
add_dependencies(cli_unfold_test edutainer)
# `edutainer papercraft`'s flags as functions: hostile numbers named by their flag, exit 2, nothing written.
ae_add_test(cli_papercraft_command_test SOURCES papercraft_command_test.cpp DEPS ae::edutainer_cli)
# verify on a folder edutainer unfold wrote, then with its files made to lie.
ae_add_test(cli_verify_net_test SOURCES verify_net_cli_test.cpp TIMEOUT 120 LABELS slow)
add_dependencies(cli_verify_net_test edutainer)
# `edutainer papercraft` on spheres, then `edutainer verify` on the folder: net and lit renders.
ae_add_test(cli_papercraft_test SOURCES papercraft_cli_test.cpp TIMEOUT 120 LABELS slow)
add_dependencies(cli_papercraft_test edutainer)
