# SPDX-License-Identifier: GPL-2.0-or-later
ae_add_test(lit_render_test
  SOURCES lit_render_test.cpp
  DEPS ae::papercraft_render)
ae_add_test(papercraft_mesh_test SOURCES paper_mesh_test.cpp DEPS ae::papercraft_mesh)
ae_add_test(papercraft_mesh_real_data_test SOURCES paper_mesh_real_data_test.cpp DEPS ae::papercraft_mesh
  LABELS shared_data slow)
