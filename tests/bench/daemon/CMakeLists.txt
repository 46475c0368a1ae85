# SPDX-License-Identifier: GPL-2.0-or-later
if(NOT TARGET ae_daemon_service OR NOT TARGET modbus::modbus)
  return()  # 8 stations on edutainer-sim over Modbus TCP: needs the daemon and AE_WITH_MODBUS
endif()
ae_add_bench(bench_daemon SOURCES bench_daemon.cpp DEPS ae::daemon_service)
