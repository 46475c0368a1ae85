// SPDX-License-Identifier: GPL-2.0-or-later
// An HttpApi for tests: bound to 127.0.0.1 on a port the kernel picks, and that port read back.
#pragma once

#include <string>

#include "daemon/api/http_api.h"

namespace ae::daemon::test {

inline show::ApiConfig loopback_any_port() {
  show::ApiConfig c;
  c.listen = "127.0.0.1:0";
  return c;
}

/// The port of a started HttpApi (its address() is "127.0.0.1:PORT").
inline int port_of(const HttpApi& api) { return std::stoi(api.address().substr(api.address().rfind(':') + 1)); }

}  // namespace ae::daemon::test
