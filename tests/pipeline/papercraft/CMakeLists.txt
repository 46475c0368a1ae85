# SPDX-License-Identifier: GPL-2.0-or-later
ae_add_test(papercraft_mesh_test SOURCES paper_mesh_test.cpp DEPS ae::papercraft_mesh)
ae_add_test(papercraft_mesh_real_data_test SOURCES paper_mesh_real_data_test.cpp DEPS ae::papercraft_mesh
  LABELS shared_data slow)
ae_add_test(papercraft_mesh_sweep_test SOURCES paper_mesh_sweep_test.cpp DEPS ae::papercraft_mesh LABELS slow TIMEOUT 600)
# Packing and the net files, on hand-made nets (net_fixtures.h), independent of the unfolder.
ae_add_test(papercraft_pack_test SOURCES pack_test.cpp DEPS ae::papercraft_output)
ae_add_test(papercraft_net_obj_test SOURCES net_obj_test.cpp DEPS ae::papercraft_output)
# The SVG test also checks label placement on the real unfolder's net.
ae_add_test(papercraft_net_svg_test SOURCES net_svg_test.cpp DEPS ae::papercraft_output ae::papercraft_unfold pugixml::pugixml opencv::imgcodecs)
ae_add_test(papercraft_net_pdf_test SOURCES net_pdf_test.cpp DEPS ae::papercraft_output fmt::fmt)
ae_add_test(papercraft_net_report_test SOURCES net_report_test.cpp DEPS ae::papercraft_output)
ae_add_test(papercraft_unfold_test SOURCES unfold_test.cpp unfold_errors_test.cpp overlap_2d_test.cpp
  DEPS ae::papercraft_unfold clipper::clipper)
ae_add_test(papercraft_single_piece_test SOURCES single_piece_test.cpp DEPS ae::papercraft_unfold LABELS slow)
ae_add_test(papercraft_texture_test
  SOURCES texture_test.cpp
  DEPS ae::papercraft_texture)
# On a real net (unfold + pack_pieces).
ae_add_test(papercraft_texture_real_net_test
  SOURCES texture_real_net_test.cpp
  DEPS ae::papercraft_texture ae::papercraft_unfold ae::papercraft_output)
ae_add_test(lit_render_test SOURCES lit_render_test.cpp DEPS ae::papercraft_render)
# The net checker and reader on hand-made tetrahedron and cube nets (hand_nets.h).
ae_add_test(papercraft_net_check_test SOURCES net_check_test.cpp DEPS ae::papercraft_check fmt::fmt)
