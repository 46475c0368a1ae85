# SPDX-License-Identifier: GPL-2.0-or-later
ae_add_test(print_page_test SOURCES print_page_test.cpp DEPS ae::print)
ae_add_test(print_pdf_test SOURCES print_pdf_test.cpp DEPS ae::print ZLIB::ZLIB)
ae_add_test(print_png_test SOURCES print_png_test.cpp DEPS ae::print opencv::imgcodecs)  # an independent decoder checks ours
ae_add_test(print_output_set_test SOURCES print_output_set_test.cpp DEPS ae::print)
