// SPDX-License-Identifier: GPL-2.0-or-later
// edutainerctl's one HTTP exchange with a running edutainerd (cpp-httplib's client). The
// controller never links daemon code: it only speaks the API's JSON (docs/api.md). Built
// without AE_WITH_HTTP, every exchange fails saying so.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "firmware_iface/core/result.h"

namespace ae::controller::cli {

inline constexpr const char* kDefaultApiUrl = "http://127.0.0.1:8470";

struct DaemonArgs {
  std::string api = kDefaultApiUrl;                 // http://HOST:PORT of edutainerd's [api] listen
  std::optional<std::filesystem::path> token_file;  // the bearer token, for a daemon that needs one
};

struct HttpReply {
  int status = 0;
  std::string body;
};

/// "http://HOST[:PORT]" checked: the scheme, a host, a port 1-65535, nothing after but "/".
[[nodiscard]] Status check_api_url(const std::string& url);

/// The path segment for a station name, percent-encoded (a name may hold spaces, slashes...).
[[nodiscard]] std::string encode_path_segment(const std::string& segment);

/// One request to the daemon; an error (naming the URL) when nothing answers there.
/// @param method  "GET" or "POST"
/// @param body    a JSON text for POST ("" for none)
[[nodiscard]] Result<HttpReply> daemon_request(const DaemonArgs& args, const std::string& method,
                                               const std::string& path, const std::string& body);

}  // namespace ae::controller::cli
