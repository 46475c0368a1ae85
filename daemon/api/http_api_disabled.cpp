// SPDX-License-Identifier: GPL-2.0-or-later
// HttpApi in a build configured with AE_WITH_HTTP=OFF: the daemon still builds and runs its
// show; start() says the API is not in this build.
#include "daemon/api/http_api.h"

namespace ae::daemon {

struct HttpApi::Impl {};

HttpApi::HttpApi(Control&, show::ApiConfig, HttpLimits) : impl_{std::make_unique<Impl>()} {}
HttpApi::~HttpApi() = default;

Status HttpApi::start() {
  return fail(
      "this build has no HTTP API (configured with AE_WITH_HTTP=OFF: no cpp-httplib); the show runs without it");
}
Result<std::string> HttpApi::rebind(show::ApiConfig) { return start().error(); }
std::string HttpApi::address() const { return {}; }
void HttpApi::stop() {}

}  // namespace ae::daemon
