# SPDX-License-Identifier: GPL-2.0-or-later
# Rendering (X-ray product model, GL and CPU backends), brightening and CMY compositing: ae_render.
set(_ae_render_sources
  render_layers.cpp
  layer_geometry.cpp
  cpu_renderer.cpp
  brighten.cpp
  composite.cpp)
set(_ae_render_private_deps Threads::Threads)
if(TARGET osmesa::osmesa)
  list(APPEND _ae_render_sources gl_renderer.cpp)
  list(APPEND _ae_render_private_deps osmesa::osmesa)
endif()
ae_add_module(render
  SOURCES ${_ae_render_sources}
  DEPS ae::camera ae::optics ae::common_parallel opencv::opencv
  PRIVATE_DEPS ${_ae_render_private_deps})
