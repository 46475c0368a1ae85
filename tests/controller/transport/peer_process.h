// SPDX-License-Identifier: GPL-2.0-or-later
// Forwarding header for this session: the child process, ports and peer checks live in
// tests/support/ (process.h, net.h, peers.h, raw_tcp_server.h); new tests include those.
#pragma once

#include "tests/support/net.h"
#include "tests/support/peers.h"
#include "tests/support/process.h"
#include "tests/support/raw_tcp_server.h"

namespace ae::controller::test {
using Peer = ae::test::Child;
using ae::test::free_tcp_port;
using ae::test::have_program;
using ae::test::have_pymodbus;
using ae::test::RawServer;
using ae::test::tcp_port_open;
using ae::test::wait_for_port;
}  // namespace ae::controller::test
