// SPDX-License-Identifier: GPL-2.0-or-later
#include "controller/cli/daemon_commands.h"

#include <algorithm>
#include <charconv>
#include <ostream>
#include <vector>

#include "common/exit_codes.h"
#include "controller/cli/rgb_arg.h"

namespace ae::controller::cli {
namespace {

Error bad(const std::string& message) { return fail(ErrorKind::invalid_input, message); }

int report(std::ostream& err, const Error& error) {
  err << "edutainerctl: " << error.message() << "\n";
  return exit_code_for(error);
}

std::string text_of(const nlohmann::json& v, const std::string& fallback = "-") {
  if (v.is_string()) return v.get<std::string>().empty() ? fallback : v.get<std::string>();
  if (v.is_null()) return fallback;
  return v.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

/// The daemon's answer as an exit code: 2xx ok, 4xx the user's (2), anything else 1; the
/// daemon's {"error": ...} goes to err as it said it.
int outcome(const HttpReply& reply, const std::string& api, std::ostream& err) {
  if (reply.status >= 200 && reply.status < 300) return kExitOk;
  const auto body = nlohmann::json::parse(reply.body, nullptr, false);
  const std::string message =
      body.is_object() && body.contains("error") ? text_of(body["error"]) : reply.body.substr(0, 300);
  err << "edutainerctl: " << api << " answered " << reply.status << ": " << message << "\n";
  return reply.status >= 400 && reply.status < 500 ? kExitUsage : kExitFailure;
}

int post(const DaemonArgs& args, const std::string& path, const std::string& body, const std::string& done,
         std::ostream& out, std::ostream& err) {
  auto reply = daemon_request(args, "POST", path, body);
  if (!reply) return report(err, reply.error());
  const int code = outcome(*reply, args.api, err);
  if (code == kExitOk) out << done << "\n";
  return code;
}

std::string health_of(const nlohmann::json& devices) {
  if (!devices.is_array() || devices.empty()) return "no devices";
  std::size_t bad_count = 0;
  std::string first_problem;
  for (const auto& d : devices) {
    if (!d.is_object()) continue;
    const std::string health = d.contains("health") ? text_of(d["health"]) : "unknown";
    if (health == "ok") continue;
    ++bad_count;
    if (first_problem.empty()) {
      first_problem = (d.contains("address") ? text_of(d["address"]) : "?") + " " + health;
      if (d.contains("last_error") && !text_of(d["last_error"], "").empty())
        first_problem += ": " + text_of(d["last_error"]);
    }
  }
  if (bad_count == 0) return "ok";
  return std::to_string(bad_count) + " of " + std::to_string(devices.size()) + " failing: " + first_problem;
}

}  // namespace

Status check_api_url(const std::string& url) {
  const std::string what = "--api \"" + url.substr(0, 200) + "\"";
  std::string_view rest = url;
  if (rest.starts_with("http://"))
    rest.remove_prefix(7);
  else if (rest.starts_with("https://"))
    rest.remove_prefix(8);
  else
    return bad(what + ": expected http://HOST:PORT, e.g. " + std::string(kDefaultApiUrl));
  if (rest.ends_with('/')) rest.remove_suffix(1);
  std::string_view host = rest, port;
  if (rest.starts_with('[')) {
    const auto close = rest.find(']');
    if (close == std::string_view::npos) return bad(what + ": an IPv6 host is written [ADDRESS]");
    host = rest.substr(0, close + 1);
    if (close + 1 < rest.size()) {
      if (rest[close + 1] != ':') return bad(what + ": expected http://HOST:PORT");
      port = rest.substr(close + 2);
    }
  } else if (const auto colon = rest.rfind(':'); colon != std::string_view::npos) {
    host = rest.substr(0, colon);
    port = rest.substr(colon + 1);
  }
  if (host.empty() || host.find_first_of("/?#@ ") != std::string_view::npos)
    return bad(what + ": expected http://HOST:PORT (no path, no user)");
  if (!port.empty() || rest.ends_with(':')) {
    int p = 0;
    const auto [end, ec] = std::from_chars(port.data(), port.data() + port.size(), p);
    if (port.empty() || ec != std::errc{} || end != port.data() + port.size() || p < 1 || p > 65535)
      return bad(what + ": the port must be a number 1-65535");
  }
  return ok();
}

std::string encode_path_segment(const std::string& segment) {
  static constexpr char kHex[] = "0123456789ABCDEF";
  std::string out;
  for (unsigned char c : segment) {
    const bool unreserved = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-' ||
                            c == '_' || c == '.' || c == '~';
    if (unreserved) {
      out += static_cast<char>(c);
    } else {
      out += '%';
      out += kHex[c >> 4];
      out += kHex[c & 15];
    }
  }
  return out;
}

Result<nlohmann::json> reveal_body(const RevealArgs& a) {
  if (a.station.empty()) return bad("reveal: give the STATION (its name in the show file)");
  const int given = int(a.light.has_value()) + int(a.rgb.has_value()) + int(a.structure.has_value());
  if (given != 1) return bad("reveal: give exactly one of --light, --rgb, --structure");
  nlohmann::json body = nlohmann::json::object();
  if (a.light) {
    static constexpr std::string_view kLights[] = {"red", "green", "blue", "white", "off"};
    if (std::find(std::begin(kLights), std::end(kLights), *a.light) == std::end(kLights))
      return bad("--light \"" + *a.light + "\": one of red, green, blue, white, off");
    body["light"] = *a.light;
  }
  if (a.rgb) {
    auto v = parse_rgb_arg(*a.rgb);
    if (!v) return bad("--rgb \"" + *a.rgb + "\": " + v.error().message());
    body["rgb"] = *v;
  }
  if (a.structure) {
    if (a.structure->empty()) return bad("--structure: give a structure name of the station's print");
    body["structure"] = *a.structure;
  }
  if (a.hold_ms) {
    if (*a.hold_ms < 1 || *a.hold_ms > kMaxHoldMs)
      return bad("--hold-ms " + std::to_string(*a.hold_ms) + ": expected 1-" + std::to_string(kMaxHoldMs) + " ms");
    body["hold_ms"] = *a.hold_ms;
  }
  return body;
}

std::string format_status(const nlohmann::json& state) {
  std::vector<std::vector<std::string>> rows = {{"STATION", "LIGHT", "REVEALS", "SOURCE", "HEALTH"}};
  const nlohmann::json stations =
      state.is_object() && state.contains("stations") ? state["stations"] : nlohmann::json{};
  if (stations.is_array()) {
    for (const auto& s : stations) {
      if (!s.is_object()) continue;
      std::string light = s.contains("light") ? text_of(s["light"]) : "-";
      if (light == "rgb" && s.contains("rgb") && s["rgb"].is_array()) {
        std::string parts;
        for (const auto& c : s["rgb"]) parts += (parts.empty() ? "" : ",") + text_of(c);
        light += " " + parts;
      }
      if (s.contains("open") && s["open"].is_boolean() && !s["open"].get<bool>()) light += " (closed)";
      if (s.contains("hold_left_s") && s["hold_left_s"].is_number())
        light += " (hold " + std::to_string(static_cast<long long>(s["hold_left_s"].get<double>() + 0.5)) + " s)";
      rows.push_back({s.contains("name") ? text_of(s["name"]) : "?", light,
                      s.contains("reveals") ? text_of(s["reveals"]) : "-",
                      s.contains("source") ? text_of(s["source"]) : "-",
                      health_of(s.contains("devices") ? s["devices"] : nlohmann::json{})});
    }
  }
  std::vector<std::size_t> width(rows[0].size(), 0);
  for (const auto& r : rows)
    for (std::size_t i = 0; i < r.size(); ++i) width[i] = std::max(width[i], r[i].size());
  std::string out;
  if (state.is_object() && state.contains("show"))
    out +=
        "show " + text_of(state["show"]) +
        (state.contains("blackout") && state["blackout"] == true ? "   BLACKOUT (cycle or reveal a station to end it)"
                                                                 : "") +
        "\n";
  if (state.is_object() && state.contains("reload") && state["reload"].is_object() &&
      state["reload"].value("ok", true) == false)
    out += "last reload FAILED, the show before it runs: " + text_of(state["reload"].value("message", "")) + "\n";
  for (const auto& r : rows) {
    std::string line;
    for (std::size_t i = 0; i < r.size(); ++i)
      line += i + 1 == r.size() ? r[i] : r[i] + std::string(width[i] - r[i].size() + 2, ' ');
    out += line + "\n";
  }
  if (rows.size() == 1) out += "(no stations)\n";
  return out;
}

int run_status(const DaemonArgs& args, std::ostream& out, std::ostream& err) {
  auto reply = daemon_request(args, "GET", "/api/v1/state", "");
  if (!reply) return report(err, reply.error());
  if (const int code = outcome(*reply, args.api, err); code != kExitOk) return code;
  const auto state = nlohmann::json::parse(reply->body, nullptr, false);
  if (!state.is_object()) {
    err << "edutainerctl: " << args.api << " answered something that is not the daemon's state JSON\n";
    return kExitFailure;
  }
  out << format_status(state);
  return kExitOk;
}

int run_reveal(const DaemonArgs& args, const RevealArgs& reveal, std::ostream& out, std::ostream& err) {
  auto body = reveal_body(reveal);
  if (!body) return report(err, body.error());
  return post(args, "/api/v1/stations/" + encode_path_segment(reveal.station) + "/reveal", body->dump(),
              reveal.station + ": " + body->dump(), out, err);
}

int run_cycle(const DaemonArgs& args, const std::string& station, std::ostream& out, std::ostream& err) {
  if (station.empty()) return report(err, bad("cycle: give the STATION"));
  return post(args, "/api/v1/stations/" + encode_path_segment(station) + "/cycle", "",
              station + ": back to its program", out, err);
}

int run_blackout(const DaemonArgs& args, std::ostream& out, std::ostream& err) {
  return post(args, "/api/v1/blackout", "", "blackout: every station off until cycle or reveal", out, err);
}

}  // namespace ae::controller::cli
