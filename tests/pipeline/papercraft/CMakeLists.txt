# SPDX-License-Identifier: GPL-2.0-or-later
ae_add_test(papercraft_mesh_test SOURCES paper_mesh_test.cpp DEPS ae::papercraft_mesh)
ae_add_test(papercraft_mesh_real_data_test SOURCES paper_mesh_real_data_test.cpp DEPS ae::papercraft_mesh
  LABELS shared_data slow)
ae_add_test(papercraft_mesh_sweep_test SOURCES paper_mesh_sweep_test.cpp DEPS ae::papercraft_mesh LABELS slow TIMEOUT 600)
ae_add_test(papercraft_unfold_test SOURCES unfold_test.cpp unfold_errors_test.cpp overlap_2d_test.cpp
  DEPS ae::papercraft_unfold clipper::clipper)
ae_add_test(papercraft_single_piece_test SOURCES single_piece_test.cpp DEPS ae::papercraft_unfold LABELS slow)
