# SPDX-License-Identifier: GPL-2.0-or-later
# Meshes, volumes, cameras, rendering, the recipe, compositing, print output, and the `edutainer` CLI.
ae_add_present_subdirectories(mesh volume camera render print calibration recipe papercraft app cli)
