# SPDX-License-Identifier: GPL-2.0-or-later
ae_add_test(calibration_chart_test SOURCES chart_test.cpp DEPS ae::calibration)
# Simulated phone photos (1200 x 1600, JPEG): about a second per photo; left out of the ASan run.
ae_add_test(calibration_calibrate_test SOURCES calibrate_test.cpp DEPS ae::calibration LABELS slow)
ae_add_test(calibration_photocheck_test SOURCES photocheck_test.cpp DEPS ae::calibration LABELS slow)
# The commands in-process, and print2d --markers end to end (a small print at 100 dpi).
ae_add_test(calibration_cli_test SOURCES calibration_cli_test.cpp DEPS ae::edutainer_cli LABELS slow)
