# SPDX-License-Identifier: GPL-2.0-or-later
ae_add_test(ctl_transport_errors_test SOURCES ctl_transport_errors_test.cpp DEPS ae::transport)
ae_add_test(ctl_modbus_link_test SOURCES ctl_modbus_link_test.cpp DEPS ae::devices modbus::modbus TIMEOUT 60)
target_compile_definitions(ctl_modbus_link_test PRIVATE AE_PEERS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../peers")
