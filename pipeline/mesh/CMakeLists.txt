# SPDX-License-Identifier: GPL-2.0-or-later
# Mesh input layer: readers (OBJ/STL/PLY/OFF through OpenMesh, own VTK legacy and VTP readers),
# weld, degenerate removal, checks, decimation, layer globs and the parallel loader.
ae_add_module(mesh
  SOURCES
    header_counts.cpp
    vtk_data.cpp
    validate_mesh.cpp
    read_vtk_legacy.cpp
    read_vtp.cpp
    read_mesh.cpp
    weld.cpp
    remove_degenerate.cpp
    check.cpp
    decimate.cpp
    layer_files.cpp
    load_meshes.cpp
  DEPS ae::common_files openmesh::openmesh ZLIB::ZLIB fmt::fmt ae::firmware_iface ae::common_parallel
  PRIVATE_DEPS pugixml::pugixml)
