# SPDX-License-Identifier: GPL-2.0-or-later
# Meshes, scene and recipe, rendering, compositing, print output, and the `edutainer` CLI.
ae_add_present_subdirectories(mesh volume scene render print papercraft app cli)
