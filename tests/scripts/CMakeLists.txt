# SPDX-License-Identifier: GPL-2.0-or-later
# The scripts' own checks must be able to fail: each runs against a tree with known violations.
find_program(AE_SYSTEM_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(AE_SYSTEM_PYTHON)
  add_test(NAME ScriptsCheckIncludes.SelfTest
           COMMAND ${AE_SYSTEM_PYTHON} ${PROJECT_SOURCE_DIR}/scripts/check_includes.py --self-test)
  set_tests_properties(ScriptsCheckIncludes.SelfTest PROPERTIES LABELS scripts TIMEOUT 60)
endif()
