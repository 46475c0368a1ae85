# SPDX-License-Identifier: GPL-2.0-or-later
if(NOT TARGET modbus::modbus)
  return()  # a round trip against a Modbus server: needs AE_WITH_MODBUS
endif()
ae_add_bench(bench_modbus_roundtrip SOURCES bench_modbus_roundtrip.cpp DEPS ae::devices)
