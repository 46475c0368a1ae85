# SPDX-License-Identifier: GPL-2.0-or-later
# Tests of pipeline/volume. The Cranium tests read Debian's invesalius-examples package and skip
# cleanly where it is not installed.
ae_add_test(volume_inv3_test SOURCES inv3_test.cpp DEPS ae::volume ZLIB::ZLIB)
ae_add_test(volume_isosurface_test SOURCES isosurface_test.cpp DEPS ae::volume ae::mesh)
ae_add_test(volume_airways_test SOURCES airways_test.cpp DEPS ae::volume ae::mesh)
ae_add_test(volume_patient_frame_test SOURCES patient_frame_test.cpp DEPS ae::volume ae::mesh)
ae_add_test(volume_source_test SOURCES volume_source_test.cpp DEPS ae::volume ae::mesh)
if(AE_BUILD_BENCH)
  ae_add_bench(volume_bench SOURCES volume_bench.cpp DEPS ae::volume ae::mesh)
endif()
