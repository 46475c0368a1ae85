# SPDX-License-Identifier: GPL-2.0-or-later
ae_add_test(render_test
  SOURCES render_layers_test.cpp composite_test.cpp
  DEPS ae::render)
