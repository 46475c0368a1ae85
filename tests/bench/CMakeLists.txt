# SPDX-License-Identifier: GPL-2.0-or-later
# Benchmarks: plain executables under build/bench, never part of ctest (docs/performance.md).
file(GLOB _ae_children LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(SORT _ae_children)
ae_add_present_subdirectories(${_ae_children})
