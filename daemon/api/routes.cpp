// SPDX-License-Identifier: GPL-2.0-or-later
#include "daemon/api/routes.h"

#include <exception>
#include <utility>

#include "daemon/api/reveal_json.h"

namespace ae::daemon {
namespace {

constexpr std::string_view kApiPrefix = "/api/";
constexpr std::string_view kStationsPrefix = "/api/v1/stations/";

ApiResponse json_response(int status, const nlohmann::json& body) {
  ApiResponse r;
  r.status = status;
  r.body = body.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  return r;
}

ApiResponse status_response(const Status& s) {
  if (!s.ok()) return error_response(http_status_for(s.error().kind()), s.error().message());
  return json_response(200, {{"ok", true}});
}

ApiResponse wrong_method(std::string_view method, std::string_view path, std::string allow) {
  ApiResponse r =
      error_response(405, std::string(method) + " is not allowed on " + std::string(path) + "; use " + allow);
  r.allow = std::move(allow);
  return r;
}

/// A station route "/api/v1/stations/NAME/ACTION": NAME and ACTION, or nullopt.
struct StationRoute {
  std::string station, action;
};
std::optional<StationRoute> station_route(std::string_view path) {
  if (!path.starts_with(kStationsPrefix)) return std::nullopt;
  path.remove_prefix(kStationsPrefix.size());
  const auto slash = path.find('/');
  if (slash == std::string_view::npos || slash == 0) return std::nullopt;
  StationRoute r{percent_decode(path.substr(0, slash)), std::string(path.substr(slash + 1))};
  if (r.action.find('/') != std::string::npos) return std::nullopt;
  return r;
}

}  // namespace

std::string percent_decode(std::string_view segment) {
  const auto hex = [](char c) -> int {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
  };
  std::string out;
  for (std::size_t i = 0; i < segment.size(); ++i) {
    if (segment[i] == '%' && i + 2 < segment.size() && hex(segment[i + 1]) >= 0 && hex(segment[i + 2]) >= 0) {
      out += static_cast<char>(hex(segment[i + 1]) * 16 + hex(segment[i + 2]));
      i += 2;
    } else {
      out += segment[i];
    }
  }
  return out;
}

int http_status_for(ErrorKind kind) {
  switch (kind) {
    case ErrorKind::not_found: return 404;
    case ErrorKind::invalid_input: return 400;
    default: return 500;
  }
}

ApiResponse error_response(int status, std::string_view message) {
  return json_response(status, {{"error", std::string(message)}});
}

bool bearer_matches(std::string_view authorization, std::string_view token) {
  constexpr std::string_view scheme = "Bearer ";
  if (token.empty() || authorization.size() != scheme.size() + token.size()) return false;
  unsigned diff = 0;
  for (std::size_t i = 0; i < scheme.size(); ++i)  // the scheme is case-insensitive (RFC 7235)
    diff |= static_cast<unsigned char>(authorization[i] | 0x20) ^ static_cast<unsigned char>(scheme[i] | 0x20);
  for (std::size_t i = 0; i < token.size(); ++i)
    diff |= static_cast<unsigned char>(authorization[scheme.size() + i]) ^ static_cast<unsigned char>(token[i]);
  return diff == 0;
}

Router::Router(Control& control, std::optional<std::string> token, std::string_view staff_page)
    : control_{control}, token_{std::move(token)}, staff_page_{staff_page} {}

ApiResponse Router::handle(const ApiRequest& request) const {
  try {
    return route(request);
  } catch (const std::exception& e) {
    return error_response(500, std::string("internal error: ") + e.what());
  } catch (...) {
    return error_response(500, "internal error");
  }
}

ApiResponse Router::route(const ApiRequest& request) const {
  const std::string& m = request.method;
  const std::string& path = request.path;
  if (path == "/" || path == "/index.html") {
    if (m != "GET") return wrong_method(m, path, "GET");
    ApiResponse r;
    r.content_type = "text/html; charset=utf-8";
    r.body = std::string(staff_page_);
    return r;
  }
  if (!path.starts_with(kApiPrefix)) return error_response(404, "no such page: " + path + " (the staff page is /)");
  if (token_ && !bearer_matches(request.authorization, *token_)) {
    ApiResponse r = error_response(401, request.authorization.empty()
                                            ? "this API needs \"Authorization: Bearer TOKEN\" (the [api] token_file)"
                                            : "wrong bearer token");
    r.want_credentials = true;
    return r;
  }

  // Browsers send Origin on every POST; another site's page may send a "simple" cross-origin POST
  // without asking first, so only the page's own origin may command. curl sends none.
  if (m != "GET" && !request.origin.empty() && request.origin != "http://" + request.host &&
      request.origin != "https://" + request.host)
    return error_response(403, "cross-site request from " + request.origin + " refused");

  if (path == "/api/v1/state") {
    if (m != "GET") return wrong_method(m, path, "GET");
    return json_response(200, control_.state());
  }
  if (path == "/api/v1/blackout" || path == "/api/v1/reload") {
    if (m != "POST") return wrong_method(m, path, "POST");
    return status_response(path == "/api/v1/blackout" ? control_.blackout() : control_.reload());
  }
  if (const auto sr = station_route(path); sr && (sr->action == "reveal" || sr->action == "cycle")) {
    if (m != "POST") return wrong_method(m, path, "POST");
    if (sr->action == "cycle") return status_response(control_.cycle(sr->station));
    auto json = parse_json_body(request.body);
    if (!json) return error_response(400, json.error().message());
    auto reveal = parse_reveal(*json);
    if (!reveal) return error_response(400, reveal.error().message());
    return status_response(control_.reveal(sr->station, *reveal));
  }
  return error_response(404, "no such route: " + path + " (docs/api.md lists them)");
}

}  // namespace ae::daemon
