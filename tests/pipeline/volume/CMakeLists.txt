# SPDX-License-Identifier: GPL-2.0-or-later
ae_add_test(volume_inv3_test SOURCES inv3_test.cpp DEPS ae::volume ZLIB::ZLIB)
ae_add_test(volume_isosurface_test SOURCES isosurface_test.cpp DEPS ae::volume ae::mesh)
