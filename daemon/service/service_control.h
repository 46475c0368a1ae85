// SPDX-License-Identifier: GPL-2.0-or-later
// The daemon's side of contract §2: the HTTP API's Control, forwarded to the Service (which is
// thread-safe), and the reload's view of the HTTP server. Header-only so the service library
// builds without the API.
#pragma once

#include "daemon/api/control.h"
#include "daemon/api/http_api.h"
#include "daemon/service/service.h"

namespace ae::daemon {

class ServiceControl final : public Control {
 public:
  explicit ServiceControl(Service& service) : service_{service} {}
  [[nodiscard]] nlohmann::json state() override { return service_.state(); }
  [[nodiscard]] Status reveal(const std::string& station, const show::RevealRequest& r) override {
    return service_.reveal(station, r);
  }
  [[nodiscard]] Status cycle(const std::string& station) override { return service_.cycle(station); }
  [[nodiscard]] Status blackout() override { return service_.blackout(); }
  [[nodiscard]] Status reload() override { return service_.reload(); }

 private:
  Service& service_;
};

/// The reload's view of the HTTP server (Service::set_api_listener).
class HttpApiListener final : public ApiListener {
 public:
  explicit HttpApiListener(HttpApi& api) : api_{api} {}
  [[nodiscard]] Result<std::string> rebind(const show::ApiConfig& config) override { return api_.rebind(config); }

 private:
  HttpApi& api_;
};

}  // namespace ae::daemon
