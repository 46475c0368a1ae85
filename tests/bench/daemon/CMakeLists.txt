# SPDX-License-Identifier: GPL-2.0-or-later
if(NOT TARGET ae_daemon_service OR NOT TARGET modbus::modbus)
  return()  # 8 stations on edutainer-sim over Modbus TCP: needs the daemon and AE_WITH_MODBUS
endif()
ae_add_bench(bench_daemon SOURCES bench_daemon.cpp DEPS ae::daemon_service)
if(AE_WITH_HTTP AND TARGET httplib::httplib)
  # the command also through the HTTP API (cpp-httplib client -> HttpApi -> Control)
  target_link_libraries(bench_daemon PRIVATE ae::daemon_api httplib::httplib)
  target_compile_definitions(bench_daemon PRIVATE AE_BENCH_HTTP=1)
endif()
