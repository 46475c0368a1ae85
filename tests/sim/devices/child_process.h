// SPDX-License-Identifier: GPL-2.0-or-later
// Forwarding header for this session: Child, run(), have_program() and read_text() live in
// tests/support/process.h, free_tcp_port(), wait_for_port() and wait_for_path() in tests/support/net.h.
#pragma once

#include "tests/support/net.h"
#include "tests/support/process.h"
