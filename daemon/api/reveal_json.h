// SPDX-License-Identifier: GPL-2.0-or-later
// The body of POST /api/v1/stations/NAME/reveal, read strictly: exactly one of "light", "rgb",
// "structure", an optional "hold_ms", nothing else. Pure (no I/O), fuzzed (tests/fuzz).
#pragma once

#include <nlohmann/json.hpp>

#include <string_view>

#include "daemon/show/engine.h"
#include "firmware_iface/core/result.h"

namespace ae::daemon {

/// The longest hold a request may ask for: the show parser's ceiling (24 h); the engine refuses
/// holds over the show's own max_hold (1 h by default) with invalid_input, naming it.
inline constexpr long long kMaxHoldMs = show::limits::max_hold.count();
/// The longest structure name taken (a print report's names are short words).
inline constexpr std::size_t kMaxStructureName = 128;

/// A reveal request from its JSON body.
/// @param[in] body  {"light": "red|green|blue|white|off"} | {"rgb": [R, G, B]} (integers 0-255)
///                  | {"structure": "vessels"}, each with an optional "hold_ms": 1-kMaxHoldMs
/// @return the request, or an invalid_input error naming the key and what it must be
[[nodiscard]] Result<show::RevealRequest> parse_reveal(const nlohmann::json& body);

/// A JSON document from a request body, without exceptions escaping.
/// @return the document, or invalid_input "bad JSON: ..." with the parser's line and column
[[nodiscard]] Result<nlohmann::json> parse_json_body(std::string_view text);

}  // namespace ae::daemon
