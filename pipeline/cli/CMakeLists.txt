# SPDX-License-Identifier: GPL-2.0-or-later
ae_add_executable(edutainer SOURCES edutainer.cpp DEPS ae::app CLI11::CLI11 fmt::fmt)
