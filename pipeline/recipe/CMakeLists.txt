# SPDX-License-Identifier: GPL-2.0-or-later
# The recipe (ae_recipe): what a print asks for, read from TOML or flags. Above the renderer, the
# print output and optics, whose settings it carries.
ae_add_module(recipe
  SOURCES
    recipe.cpp
  DEPS ae::camera ae::mesh ae::print ae::render ae::optics ae::common_config fmt::fmt ae::firmware_iface)
