# SPDX-License-Identifier: GPL-2.0-or-later
ae_add_test(papercraft_texture_test
  SOURCES texture_test.cpp
  DEPS ae::papercraft_texture)
# On a real net (unfold + pack_pieces), once the unfolder and the packer are in the tree.
if(TARGET ae::papercraft_unfold AND TARGET ae::papercraft_output)
  ae_add_test(papercraft_texture_real_net_test
    SOURCES texture_real_net_test.cpp
    DEPS ae::papercraft_texture ae::papercraft_unfold ae::papercraft_output)
endif()
