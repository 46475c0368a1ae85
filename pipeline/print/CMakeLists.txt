# SPDX-License-Identifier: GPL-2.0-or-later
# Print output: page layout, legend, DeviceCMYK PDF (libharu), PNG previews, atomic output sets.
ae_add_module(print
  SOURCES
    hpdf_doc.cpp
    legend.cpp
    output_set.cpp
    page.cpp
    winansi.cpp
    write_cmyk_pdf.cpp
    write_png.cpp
  DEPS hpdf::hpdf opencv::opencv ZLIB::ZLIB fmt::fmt ae::firmware_iface)
