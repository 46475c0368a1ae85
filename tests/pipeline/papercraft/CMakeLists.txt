# SPDX-License-Identifier: GPL-2.0-or-later
ae_add_test(lit_render_test
  SOURCES lit_render_test.cpp
  DEPS ae::papercraft_render)
