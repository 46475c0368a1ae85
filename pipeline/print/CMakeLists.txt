# SPDX-License-Identifier: GPL-2.0-or-later
# Print output: page layout, legend, DeviceCMYK PDF (libharu), PNG previews and masks (libpng), atomic output sets.
ae_add_module(print
  SOURCES
    hpdf_doc.cpp
    legend.cpp
    markers.cpp
    output_set.cpp
    page.cpp
    read_cmyk_pdf.cpp
    read_png.cpp
    winansi.cpp
    write_cmyk_pdf.cpp
    write_png.cpp
  DEPS hpdf::hpdf opencv::opencv opencv::aruco nlohmann_json::nlohmann_json PNG::PNG ZLIB::ZLIB fmt::fmt ae::firmware_iface ae::common_files ae::common_parallel)
