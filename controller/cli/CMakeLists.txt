# SPDX-License-Identifier: GPL-2.0-or-later
# edutainerctl: the bring-up CLI (thin main over commands.cpp).
ae_add_executable(edutainerctl
  SOURCES edutainerctl.cpp commands.cpp
  DEPS ae::devices CLI11::CLI11)
