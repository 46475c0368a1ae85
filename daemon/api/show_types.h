// SPDX-License-Identifier: GPL-2.0-or-later
// The two ae_show types the API needs (contract §1), from the show's own headers now that the
// "show" branch has landed (this file stood in for them until then).
#pragma once

#include "daemon/show/engine.h"     // ae::show::RevealRequest
#include "daemon/show/show_file.h"  // ae::show::ApiConfig
