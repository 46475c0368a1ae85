// SPDX-License-Identifier: GPL-2.0-or-later
#include "daemon/api/reveal_json.h"

#include <array>
#include <cmath>
#include <string>

namespace ae::daemon {
namespace {

constexpr std::array<std::string_view, 5> kLights = {"red", "green", "blue", "white", "off"};
constexpr std::array<std::string_view, 4> kKeys = {"light", "rgb", "structure", "hold_ms"};

Error bad(const std::string& message) { return fail(ErrorKind::invalid_input, message); }

/// What a JSON value is, for a message ("a string", "the number 12.5").
std::string describe(const nlohmann::json& v) {
  if (v.is_number()) return "the number " + v.dump();
  if (v.is_string()) return "the string " + v.dump().substr(0, 80);
  if (v.is_null()) return "null";
  if (v.is_boolean()) return v.dump();
  if (v.is_array()) return "an array";
  return "an object";
}

/// An integer within [lo, hi]: JSON integers, or floats with an integral finite value (255.0);
/// 1e999 (infinite once read), 12.5 and "12" are refused.
Result<long long> integer_in(const nlohmann::json& v, long long lo, long long hi, const std::string& what) {
  const std::string range = what + " must be an integer " + std::to_string(lo) + "-" + std::to_string(hi);
  if (v.is_number_unsigned()) {
    const auto u = v.get<std::uint64_t>();
    if (u > static_cast<std::uint64_t>(hi) || static_cast<long long>(u) < lo) return bad(range + ", got " + v.dump());
    return static_cast<long long>(u);
  }
  if (v.is_number_integer()) {
    const auto i = v.get<std::int64_t>();
    if (i < lo || i > hi) return bad(range + ", got " + v.dump());
    return static_cast<long long>(i);
  }
  if (v.is_number_float()) {
    const double d = v.get<double>();
    if (!std::isfinite(d) || d != std::floor(d)) return bad(range + ", got " + describe(v));
    if (d < static_cast<double>(lo) || d > static_cast<double>(hi)) return bad(range + ", got " + v.dump());
    return static_cast<long long>(d);
  }
  return bad(range + ", got " + describe(v));
}

std::string joined(auto const& names) {
  std::string s;
  for (auto n : names) s += (s.empty() ? "" : ", ") + std::string(n);
  return s;
}

}  // namespace

Result<show::RevealRequest> parse_reveal(const nlohmann::json& body) {
  if (!body.is_object())
    return bad("a reveal body must be a JSON object like {\"light\": \"blue\", \"hold_ms\": 3000}, got " +
               describe(body));
  for (const auto& [key, value] : body.items()) {
    bool known = false;
    for (auto k : kKeys) known = known || key == k;
    if (!known) return bad("unknown key \"" + key.substr(0, 64) + "\" in a reveal body; known: " + joined(kKeys));
  }
  const int given = static_cast<int>(body.contains("light")) + static_cast<int>(body.contains("rgb")) +
                    static_cast<int>(body.contains("structure"));
  if (given != 1)
    return bad(std::string(given == 0 ? "a reveal body needs" : "a reveal body takes only") +
               " one of \"light\", \"rgb\", \"structure\"");

  show::RevealRequest r;
  if (const auto it = body.find("light"); it != body.end()) {
    if (!it->is_string()) return bad("\"light\" must be one of " + joined(kLights) + ", got " + describe(*it));
    const auto& name = it->get_ref<const std::string&>();
    bool known = false;
    for (auto l : kLights) known = known || name == l;
    if (!known) return bad("unknown light " + it->dump().substr(0, 80) + "; one of " + joined(kLights));
    r.light = name;
  }
  if (const auto it = body.find("rgb"); it != body.end()) {
    if (!it->is_array() || it->size() != 3)
      return bad("\"rgb\" must be an array of three integers 0-255, got " + describe(*it));
    std::array<int, 3> rgb{};
    for (std::size_t i = 0; i < 3; ++i) {
      auto c = integer_in((*it)[i], 0, 255, "rgb[" + std::to_string(i) + "]");
      if (!c) return c.error();
      rgb[i] = static_cast<int>(*c);
    }
    r.rgb = rgb;
  }
  if (const auto it = body.find("structure"); it != body.end()) {
    if (!it->is_string() || it->get_ref<const std::string&>().empty() ||
        it->get_ref<const std::string&>().size() > kMaxStructureName)
      return bad("\"structure\" must be a structure name of the station's print (1-" +
                 std::to_string(kMaxStructureName) + " characters), got " + describe(*it));
    r.structure = it->get<std::string>();
  }
  if (const auto it = body.find("hold_ms"); it != body.end()) {
    auto ms = integer_in(*it, 1, kMaxHoldMs, "\"hold_ms\"");
    if (!ms) return ms.error();
    r.hold = std::chrono::milliseconds{*ms};
  }
  return r;
}

Result<nlohmann::json> parse_json_body(std::string_view text) {
  if (text.empty()) return bad("bad JSON: the body is empty");
  try {
    return nlohmann::json::parse(text.begin(), text.end());
  } catch (const nlohmann::json::exception& e) {
    return bad(std::string("bad JSON: ") + e.what());
  }
}

}  // namespace ae::daemon
