# SPDX-License-Identifier: GPL-2.0-or-later
# Lights from the catalogue driving emulators in process through EmulatorLinks.
if(NOT TARGET ae_sim_links)
  return()
endif()
ae_add_test(simlinks_test SOURCES simlinks_test.cpp DEPS ae::sim_links LABELS sim TIMEOUT 60)
