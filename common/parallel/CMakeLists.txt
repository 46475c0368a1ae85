# SPDX-License-Identifier: GPL-2.0-or-later
# The one parallel-for (std::thread, bounded, carries exceptions and errors).
ae_add_module(common_parallel
  SOURCES parallel_for.cpp
  DEPS ae::firmware_iface Threads::Threads)
