# SPDX-License-Identifier: GPL-2.0-or-later
# The net checker and reader on hand-made tetrahedron and cube nets (hand_nets.h).
ae_add_test(papercraft_net_check_test SOURCES net_check_test.cpp DEPS ae::papercraft_check fmt::fmt)
