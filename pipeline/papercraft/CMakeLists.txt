# SPDX-License-Identifier: GPL-2.0-or-later
# Papercraft: paper mesh and shrink-wrap, native unfolding with glue tabs, packing, textures,
# net output (OBJ, SVG, PDF), lit renders of the folded model. See README.md in this folder.
# One library per stage, so each is readable and testable alone; net.h is the value they share.
ae_add_module(papercraft_net HEADER_ONLY DEPS)

# Texture: per-face views of each structure, inked and multiplied like the 2D print (texture.h).
ae_add_module(papercraft_texture
  SOURCES texture.cpp flatten.cpp
  DEPS ae::papercraft_net ae::mesh ae::render ae::camera ae::optics ae::common_parallel opencv::opencv
  PRIVATE_DEPS fmt::fmt)
