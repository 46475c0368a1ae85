# SPDX-License-Identifier: GPL-2.0-or-later
# The subcommands (commands.*) are a module of their own so tests call them without a process.
ae_add_module(edutainer_cli SOURCES commands.cpp calibration_commands.cpp plan_command.cpp unfold_command.cpp DEPS ae::app ae::calibration ae::common fmt::fmt)
ae_add_executable(edutainer SOURCES edutainer.cpp page_image_heap.cpp DEPS ae::edutainer_cli CLI11::CLI11 fmt::fmt)
