# SPDX-License-Identifier: GPL-2.0-or-later
# The calibration chart, calibrating the measured model from photos of it, and checking a photo of a print.
ae_add_module(calibration
  SOURCES
    calibrate.cpp
    chart.cpp
    fit.cpp
    ink_file.cpp
    photo.cpp
    photocheck.cpp
    rectify.cpp
    synthetic_photo.cpp
  DEPS ae::print ae::optics ae::common_files opencv::aruco JPEG::JPEG nlohmann_json::nlohmann_json fmt::fmt)
