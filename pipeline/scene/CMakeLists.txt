# SPDX-License-Identifier: GPL-2.0-or-later
# Scene: cameras and named views (ae_camera). The recipe target lives in recipe.cmake (owned separately).
ae_add_module(camera
  SOURCES camera.cpp
  DEPS)

include(${CMAKE_CURRENT_SOURCE_DIR}/recipe.cmake OPTIONAL)
