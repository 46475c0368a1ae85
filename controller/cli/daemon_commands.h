// SPDX-License-Identifier: GPL-2.0-or-later
// edutainerctl's commands for a running edutainerd: status, reveal, cycle, blackout, each one
// request to its HTTP API (daemon_client.h). Exit codes (common/exit_codes.h): 0 ok; 1 nothing
// answers at --api, or the daemon failed (5xx); 2 a bad flag, or the daemon refused (4xx: an
// unknown station, a light it cannot show), with the daemon's own message.
#pragma once

#include <nlohmann/json.hpp>

#include <iosfwd>
#include <optional>
#include <string>

#include "controller/cli/daemon_client.h"

namespace ae::controller::cli {

/// The longest --hold-ms (24 h), as the daemon's API takes (docs/api.md); the show's max_hold
/// (1 h unless the show file says otherwise) is checked by the daemon, which names it.
inline constexpr long long kMaxHoldMs = 86'400'000;

struct RevealArgs {
  std::string station;
  std::optional<std::string> light;      // red|green|blue|white|off
  std::optional<std::string> rgb;        // "R,G,B", 0-255 each
  std::optional<std::string> structure;  // a structure of the station's print ("vessels")
  std::optional<long long> hold_ms;      // 1-kMaxHoldMs; the daemon's default hold when absent
};

/// The JSON body of POST /api/v1/stations/NAME/reveal; invalid_input naming the flag.
[[nodiscard]] Result<nlohmann::json> reveal_body(const RevealArgs& args);

/// GET /api/v1/state as a table: station, light, reveals, source, health (one line each).
[[nodiscard]] std::string format_status(const nlohmann::json& state);

[[nodiscard]] int run_status(const DaemonArgs& args, std::ostream& out, std::ostream& err);
[[nodiscard]] int run_reveal(const DaemonArgs& args, const RevealArgs& reveal, std::ostream& out, std::ostream& err);
[[nodiscard]] int run_cycle(const DaemonArgs& args, const std::string& station, std::ostream& out, std::ostream& err);
[[nodiscard]] int run_blackout(const DaemonArgs& args, std::ostream& out, std::ostream& err);

}  // namespace ae::controller::cli
