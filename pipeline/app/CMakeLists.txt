# SPDX-License-Identifier: GPL-2.0-or-later
# The jobs behind the `edutainer` commands: plumbing between the modules, no algorithms of its own.
ae_add_module(app
  SOURCES
    layer_loader.cpp
    light_log.cpp
    light_sets.cpp
    plan.cpp
    print2d.cpp
    print_outputs.cpp
    unfold.cpp
    unfold_native.cpp
    progress.cpp
    report.cpp
    verification.cpp
    verify_dir.cpp
    verify_light_log.cpp
    verify_net_dir.cpp
  DEPS ae::papercraft_check ae::papercraft_output ae::papercraft_unfold ae::common_clock ae::recipe ae::mesh ae::volume ae::render ae::print ae::optics ae::common_parallel ae::device_configs ae::common_config nlohmann_json::nlohmann_json fmt::fmt)
# Where a light's spectrum finds the ink spectra when $AE_SHARED_DATA is unset (light_sets.cpp).
target_compile_definitions(ae_app PRIVATE AE_BUILD_SHARED_DATA="${AE_SHARED_DATA}")
# `edutainer papercraft` and the check of its folders: apart from ae_app, so print2d does not link
# the papercraft stages (CGAL, Clipper).
ae_add_module(app_papercraft
  SOURCES papercraft.cpp verify_papercraft.cpp
  DEPS ae::app ae::papercraft_mesh ae::papercraft_unfold ae::papercraft_output ae::papercraft_texture
       ae::papercraft_check ae::papercraft_render ae::common_files nlohmann_json::nlohmann_json fmt::fmt)
