# SPDX-License-Identifier: GPL-2.0-or-later
# The net checker and reader on hand-made tetrahedron and cube nets (hand_nets.h).
ae_add_test(papercraft_net_check_test SOURCES net_check_test.cpp DEPS ae::papercraft_check fmt::fmt)
ae_add_test(papercraft_unfold_test SOURCES unfold_test.cpp unfold_errors_test.cpp overlap_2d_test.cpp
  DEPS ae::papercraft_unfold clipper::clipper)
ae_add_test(papercraft_single_piece_test SOURCES single_piece_test.cpp DEPS ae::papercraft_unfold LABELS slow)
