# SPDX-License-Identifier: GPL-2.0-or-later
# Virtual devices that speak the real bytes, and `edutainer-sim`.
if(AE_BUILD_SIM)
  ae_add_present_subdirectories(devices cli)
endif()
