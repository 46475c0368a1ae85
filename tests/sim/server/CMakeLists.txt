# SPDX-License-Identifier: GPL-2.0-or-later
# The Modbus PDU/MBAP rules (pure), and the slave over real sockets on 127.0.0.1 (slow clients,
# many connections, host resolution) and against a libmodbus master.
if(NOT TARGET ae_sim_server)
  return()
endif()
ae_add_test(simsrv_pdu_test SOURCES simsrv_pdu_test.cpp DEPS ae::sim_server LABELS sim TIMEOUT 60)
ae_add_test(simsrv_slave_test SOURCES simsrv_slave_test.cpp DEPS ae::sim_server modbus::modbus Threads::Threads LABELS sim TIMEOUT 120)
