# SPDX-License-Identifier: GPL-2.0-or-later
if(NOT AE_BUILD_SIM)
  return()  # the emulators and edutainer-sim are not built (AE_BUILD_SIM=OFF)
endif()
# One folder per module; each adds its own test binaries.
file(GLOB _ae_children LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(SORT _ae_children)
ae_add_present_subdirectories(${_ae_children})
