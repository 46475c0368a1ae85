// SPDX-License-Identifier: GPL-2.0-or-later
// Forwarding header for this session: run_command() and quote() live in tests/support/process.h.
#pragma once

#include "tests/support/process.h"
