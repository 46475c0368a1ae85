# SPDX-License-Identifier: GPL-2.0-or-later
ae_add_test(ctl_transport_errors_test SOURCES ctl_transport_errors_test.cpp DEPS ae::transport)
ae_add_test(ctl_enumerate_test SOURCES ctl_enumerate_test.cpp DEPS ae::transport)
ae_add_test(ctl_modbus_link_test SOURCES ctl_modbus_link_test.cpp DEPS ae::devices modbus::modbus TIMEOUT 60)
target_compile_definitions(ctl_modbus_link_test PRIVATE AE_PEERS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../peers")
ae_add_test(ctl_sim_interop_test SOURCES ctl_sim_interop_test.cpp DEPS ae::devices TIMEOUT 60)
target_compile_definitions(ctl_sim_interop_test PRIVATE
  AE_REPO_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../.."
  AE_BUILD_BIN_DIR="${PROJECT_BINARY_DIR}/bin")
if(TARGET edutainer-sim)
  add_dependencies(ctl_sim_interop_test edutainer-sim)
endif()
