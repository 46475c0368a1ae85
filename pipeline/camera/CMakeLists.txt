# SPDX-License-Identifier: GPL-2.0-or-later
# Cameras and named views (ae_camera): below the renderer, which draws through them.
ae_add_module(camera
  SOURCES camera.cpp
  DEPS ae::mesh)
