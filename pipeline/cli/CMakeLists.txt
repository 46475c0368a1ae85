# SPDX-License-Identifier: GPL-2.0-or-later
ae_add_executable(edutainer SOURCES edutainer.cpp page_image_heap.cpp DEPS ae::app CLI11::CLI11 fmt::fmt)
