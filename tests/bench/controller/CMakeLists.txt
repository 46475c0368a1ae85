# SPDX-License-Identifier: GPL-2.0-or-later
ae_add_bench(bench_modbus_roundtrip SOURCES bench_modbus_roundtrip.cpp DEPS ae::devices)
target_compile_definitions(bench_modbus_roundtrip PRIVATE
  AE_PEERS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../controller/peers")
