// SPDX-License-Identifier: GPL-2.0-or-later
// The API's request handling as one pure function of (method, path, headers, body) to (status,
// body): the HTTP server (http_api.h) only carries bytes to and from it, so every route, error
// and the bearer-token check is tested without a socket and fuzzed. Routes (docs/api.md):
//   GET  /                                   the staff page (HTML)
//   GET  /api/v1/state                       Control::state()
//   POST /api/v1/stations/NAME/reveal        {"light": "blue", "hold_ms": 3000} | {"rgb": [...]} | {"structure": "..."}
//   POST /api/v1/stations/NAME/cycle
//   POST /api/v1/blackout
//   POST /api/v1/reload
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "daemon/api/control.h"

namespace ae::daemon {

struct ApiRequest {
  std::string method;         // "GET", "POST", ... (HEAD is answered as GET by the server)
  std::string path;           // as sent, still percent-encoded, without the query: a station
                              // name may hold "/" (%2F), so segments are decoded after splitting
  std::string authorization;  // the Authorization header, "" when absent
  std::string origin;         // the Origin header a browser sends, "" when absent
  std::string host;           // the Host header ("127.0.0.1:8470")
  std::string body;
};

struct ApiResponse {
  int status = 200;
  std::string content_type = "application/json";
  std::string body;
  std::string allow;              // for 405: the methods the route takes
  bool want_credentials = false;  // for 401: send WWW-Authenticate: Bearer
};

/// ErrorKind -> HTTP status: not_found 404, invalid_input 400, anything else 500.
[[nodiscard]] int http_status_for(ErrorKind kind);

/// A percent-encoded path segment decoded ("kn%2Fee" -> "kn/ee"); a "%" not followed by two
/// hex digits stays as it is.
[[nodiscard]] std::string percent_decode(std::string_view segment);

/// {"error": message} as a response (invalid UTF-8 in the message is replaced, never thrown on).
[[nodiscard]] ApiResponse error_response(int status, std::string_view message);

/// Does this Authorization header carry `token` ("Bearer TOKEN")? Compares in constant time
/// for a given token length, so the answer's timing says nothing about how much was right.
[[nodiscard]] bool bearer_matches(std::string_view authorization, std::string_view token);

class Router {
 public:
  /// @param control     the daemon
  /// @param token       when set, every /api/ route needs "Authorization: Bearer TOKEN" (the staff
  ///                    page itself does not: it holds no data and asks for the token)
  /// @param staff_page  the HTML served at /
  Router(Control& control, std::optional<std::string> token, std::string_view staff_page);

  /// The answer to one request; never throws (a Control that throws gives 500). A POST from a
  /// web page of another origin (another site open in the staff's browser) is refused with 403.
  [[nodiscard]] ApiResponse handle(const ApiRequest& request) const;

 private:
  [[nodiscard]] ApiResponse route(const ApiRequest& request) const;

  Control& control_;
  std::optional<std::string> token_;
  std::string_view staff_page_;
};

}  // namespace ae::daemon
