# SPDX-License-Identifier: GPL-2.0-or-later
# Papercraft: paper mesh and shrink-wrap, native unfolding with glue tabs, packing, textures,
# net output (OBJ, SVG, PDF), lit renders of the folded model. See README.md in this folder.
# One library per stage, so each is readable and testable alone; net.h is the value they share.
ae_add_module(papercraft_net HEADER_ONLY DEPS)

# Lit renders of the folded model and their reveal figures (lit_render.h).
ae_add_module(papercraft_render
  SOURCES lit_render.cpp
  DEPS ae::papercraft_net ae::camera ae::mesh ae::optics fmt::fmt)
