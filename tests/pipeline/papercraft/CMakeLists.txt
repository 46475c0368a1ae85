# SPDX-License-Identifier: GPL-2.0-or-later
ae_add_test(papercraft_unfold_test SOURCES unfold_test.cpp unfold_errors_test.cpp overlap_2d_test.cpp
  DEPS ae::papercraft_unfold clipper::clipper)
ae_add_test(papercraft_single_piece_test SOURCES single_piece_test.cpp DEPS ae::papercraft_unfold LABELS slow)
