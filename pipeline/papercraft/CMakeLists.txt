# SPDX-License-Identifier: GPL-2.0-or-later
# Papercraft: paper mesh and shrink-wrap, native unfolding with glue tabs, packing, textures,
# net output (OBJ, SVG, PDF), lit renders of the folded model. See README.md in this folder.
# One library per stage, so each is readable and testable alone; net.h is the value they share.
ae_add_module(papercraft_net HEADER_ONLY DEPS)
# Packing onto pages and the net files (net.obj, paper.obj, SVG, PDF, report.json).
ae_add_module(papercraft_output
  SOURCES pack.cpp net_drawing.cpp net_obj.cpp net_svg.cpp net_pdf.cpp net_report.cpp
  DEPS ae::papercraft_net ae::papercraft_unfold ae::mesh ae::print opencv::opencv nlohmann_json::nlohmann_json fmt::fmt)

# Lit renders of the folded model and their reveal figures (lit_render.h).
ae_add_module(papercraft_render
  SOURCES lit_render.cpp
  DEPS ae::papercraft_net ae::camera ae::mesh ae::optics fmt::fmt)
# A. Paper mesh: box -> subdivided/decimated -> shrink-wrapped onto the structures (CGAL AABB tree
# in closest_point.cpp only) -> offset; plus the per-layer wrapped meshes.
ae_add_module(papercraft_mesh
  SOURCES closest_point.cpp shrink_wrap.cpp enclosure.cpp paper_mesh.cpp
  DEPS ae::papercraft_net ae::mesh ae::firmware_iface ae::common_parallel fmt::fmt
  PRIVATE_DEPS CGAL::CGAL)
# Native unfolder (issue 9 §2): topology checks, island growing with exact overlap tests, glue tabs,
# the single-piece search.
ae_add_module(papercraft_unfold
  SOURCES topology.cpp overlap_2d.cpp tabs.cpp island_growth.cpp single_piece.cpp unfold.cpp
  DEPS ae::papercraft_net ae::mesh ae::firmware_iface ae::common_clock fmt::fmt)

# Texture: per-face views of each structure, inked and multiplied like the 2D print (texture.h).
ae_add_module(papercraft_texture
  SOURCES texture.cpp flatten.cpp
  DEPS ae::papercraft_net ae::mesh ae::render ae::camera ae::optics ae::common_parallel opencv::opencv
  PRIVATE_DEPS fmt::fmt)
# The independent net checker and the reader of net.obj / paper.obj / net-N.svg (issue 9 §6).
ae_add_module(papercraft_check
  SOURCES net_check.cpp read_net_obj.cpp
  DEPS ae::papercraft_net ae::common_files ae::firmware_iface
  PRIVATE_DEPS clipper::clipper pugixml::pugixml fmt::fmt)
