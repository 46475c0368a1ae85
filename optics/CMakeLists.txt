# SPDX-License-Identifier: GPL-2.0-or-later
# Inks, spectra, lights, what a sheet looks like under a light, and verification: images and
# spectra only (no meshes, no renderer), so the daemon can use it on a small exhibition PC.
ae_add_module(optics
  SOURCES
    spectrum.cpp
    cie_tables.cpp
    neugebauer.cpp
    spectra.cpp
    light.cpp
    light_set.cpp
    ink_file.cpp
    lamp_light.cpp
    ink_model.cpp
    separation.cpp
    verify.cpp
    verify_json.cpp
  DEPS opencv::opencv nlohmann_json::nlohmann_json ae::firmware_iface ae::common_files ae::common_config ae::common_parallel fmt::fmt)
