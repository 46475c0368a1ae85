// SPDX-License-Identifier: GPL-2.0-or-later
// The daemon's side of contract §2: the HTTP API's Control, forwarded to the Service (which is
// thread-safe). Header-only so the service library builds without the API.
#pragma once

#include "daemon/api/control.h"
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

}  // namespace ae::daemon
