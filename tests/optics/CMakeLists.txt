# SPDX-License-Identifier: GPL-2.0-or-later
ae_add_test(optics_spectra_test SOURCES spectra_test.cpp DEPS ae::optics)
ae_add_test(optics_light_test SOURCES light_test.cpp DEPS ae::optics)
ae_add_test(optics_ink_model_test SOURCES ink_model_test.cpp DEPS ae::optics)
ae_add_test(optics_verify_test SOURCES verify_test.cpp DEPS ae::optics)
ae_add_test(optics_lamp_light_test SOURCES lamp_light_test.cpp DEPS ae::optics)
ae_add_test(optics_ink_file_test SOURCES ink_file_test.cpp DEPS ae::optics)
ae_add_test(optics_separation_test SOURCES separation_test.cpp DEPS ae::optics)
