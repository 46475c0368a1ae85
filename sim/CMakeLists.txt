# SPDX-License-Identifier: GPL-2.0-or-later
# The optical simulator and verification, virtual devices, and `edutainer-sim`.
if(AE_BUILD_SIM)
  ae_add_present_subdirectories(optics devices cli)
endif()
