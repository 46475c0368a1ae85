# SPDX-License-Identifier: GPL-2.0-or-later
ae_add_test(mesh_readers_test SOURCES mesh_readers_test.cpp DEPS ae::mesh ZLIB::ZLIB)
ae_add_test(mesh_errors_test SOURCES mesh_errors_test.cpp DEPS ae::mesh ZLIB::ZLIB)
ae_add_test(mesh_topology_test SOURCES mesh_topology_test.cpp DEPS ae::mesh)
ae_add_test(mesh_decimate_test SOURCES mesh_decimate_test.cpp DEPS ae::mesh)
ae_add_test(mesh_layer_files_test SOURCES mesh_layer_files_test.cpp DEPS ae::mesh)
ae_add_test(mesh_real_data_test SOURCES mesh_real_data_test.cpp DEPS ae::mesh LABELS shared_data)
