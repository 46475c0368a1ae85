# SPDX-License-Identifier: GPL-2.0-or-later
ae_add_test(papercraft_texture_test
  SOURCES texture_test.cpp
  DEPS ae::papercraft_texture)
