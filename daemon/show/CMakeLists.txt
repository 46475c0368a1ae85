# SPDX-License-Identifier: GPL-2.0-or-later
# ae_show: the show file, schedules, safety checks and the pure show engine (no I/O but
# read_show, no clocks read).
ae_add_module(show
  SOURCES
    show_file.cpp
    print_report.cpp
    time.cpp
    fade_curve.cpp
    safety.cpp
    exposure.cpp
    engine.cpp
  DEPS ae::firmware_iface ae::common_config ae::common_files ae::common_clock nlohmann_json::nlohmann_json fmt::fmt)
