# SPDX-License-Identifier: GPL-2.0-or-later
ae_add_test(camera_test
  SOURCES camera_test.cpp
  DEPS ae::camera)
