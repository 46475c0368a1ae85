# SPDX-License-Identifier: GPL-2.0-or-later
ae_add_test(volume_isosurface_test SOURCES isosurface_test.cpp DEPS ae::volume ae::mesh)
