# SPDX-License-Identifier: GPL-2.0-or-later
# CT volumes and isosurfaces: the InVesalius .inv3 reader (gzip, tar, plist), crack-free
# marching cubes, airway extraction, the patient frame and layers taken from a CT project.
ae_add_module(volume
  SOURCES
    gunzip.cpp
    ustar.cpp
    plist.cpp
    inv3.cpp
    isosurface.cpp
    smooth_taubin.cpp
    airways.cpp
    patient_frame.cpp
    make_manifold.cpp
    volume_source.cpp
  DEPS ae::mesh ae::common_files ZLIB::ZLIB fmt::fmt ae::firmware_iface ae::common_parallel
  PRIVATE_DEPS pugixml::pugixml)
