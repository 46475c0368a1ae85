// SPDX-License-Identifier: GPL-2.0-or-later
// What the HTTP API (and edutainerctl through it) can ask of the running daemon. Implemented by
// the daemon; every call is thread-safe and returns promptly (the API's worker threads call it,
// never the lights), so a slow client or a flood of requests never holds up the show.
#pragma once

#include <nlohmann/json.hpp>

#include <string>

#include "daemon/show/engine.h"
#include "firmware_iface/core/result.h"

namespace ae::daemon {

class Control {
 public:
  virtual ~Control() = default;
  /// The body of GET /api/v1/state (docs/api.md gives its fields).
  [[nodiscard]] virtual nlohmann::json state() = 0;
  /// Unknown station: ErrorKind::not_found; a light, structure or hold it cannot show: invalid_input.
  [[nodiscard]] virtual Status reveal(const std::string& station, const show::RevealRequest& r) = 0;
  /// Back to the station's program (drops holds and a blackout there).
  [[nodiscard]] virtual Status cycle(const std::string& station) = 0;
  [[nodiscard]] virtual Status blackout() = 0;
  /// As SIGHUP: the new file is validated first; on an error (with file:line) the running show is kept.
  [[nodiscard]] virtual Status reload() = 0;
};

}  // namespace ae::daemon
