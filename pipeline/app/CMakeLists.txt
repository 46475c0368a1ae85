# SPDX-License-Identifier: GPL-2.0-or-later
# The jobs behind the `edutainer` commands: plumbing between the modules, no algorithms of its own.
ae_add_module(app
  SOURCES
    layer_loader.cpp
    plan.cpp
    print2d.cpp
    print_outputs.cpp
    progress.cpp
    report.cpp
    verification.cpp
    verify_dir.cpp
  DEPS ae::recipe ae::mesh ae::volume ae::render ae::print ae::optics ae::common_parallel nlohmann_json::nlohmann_json fmt::fmt)
