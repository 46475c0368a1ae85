# SPDX-License-Identifier: GPL-2.0-or-later
# The recipe (included from this folder's CMakeLists.txt, which the camera's owner keeps).
ae_add_module(recipe
  SOURCES
    ${CMAKE_CURRENT_LIST_DIR}/recipe.cpp
    ${CMAKE_CURRENT_LIST_DIR}/toml_reader.cpp
  DEPS ae::camera ae::mesh ae::print ae::render ae::optics tomlplusplus::tomlplusplus fmt::fmt ae::firmware_iface)
