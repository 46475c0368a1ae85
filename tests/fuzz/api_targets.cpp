// SPDX-License-Identifier: GPL-2.0-or-later
// Fuzz targets of edutainerd's API: any bytes as a reveal body, and as a whole request to the
// router (method, path, token and body cut from the input). Neither may crash, hang or trip a
// sanitizer; an accepted reveal must hold what parse_reveal promises, and every answer must be
// a status the API documents with a JSON body.
#include <nlohmann/json.hpp>

#include <string>

#include "daemon/api/reveal_json.h"
#include "daemon/api/routes.h"
#include "tests/fuzz/fuzz_input.h"

namespace ae::fuzz {
namespace {

void require_reveal_invariants(const show::RevealRequest& r) {
  require(int(r.light.has_value()) + int(r.rgb.has_value()) + int(r.structure.has_value()) == 1);
  if (r.rgb)
    for (int c : *r.rgb) require(c >= 0 && c <= 255);
  if (r.hold) require(r.hold->count() >= 1 && r.hold->count() <= daemon::kMaxHoldMs);
  if (r.structure) require(!r.structure->empty() && r.structure->size() <= daemon::kMaxStructureName);
}

/// A Control that accepts everything and answers a fixed state.
class NullControl : public daemon::Control {
 public:
  nlohmann::json state() override { return {{"stations", nlohmann::json::array()}}; }
  Status reveal(const std::string&, const show::RevealRequest& r) override {
    require_reveal_invariants(r);
    return ok();
  }
  Status cycle(const std::string& station) override {
    return station == "knee" ? ok() : Status{fail(ErrorKind::not_found, "unknown station")};
  }
  Status blackout() override { return ok(); }
  Status reload() override { return fail(ErrorKind::invalid_input, "show.toml:1: bad"); }
};

}  // namespace

void api_reveal_json(Input in) {
  auto json = daemon::parse_json_body(as_text(in));
  if (!json) {
    require(json.error().kind() == ErrorKind::invalid_input);
    return;
  }
  auto reveal = daemon::parse_reveal(*json);
  if (!reveal) {
    require(reveal.error().kind() == ErrorKind::invalid_input);
    return;
  }
  require_reveal_invariants(*reveal);
}

// Input: METHOD \n PATH \n AUTHORIZATION \n BODY (missing parts empty).
void api_route(Input in) {
  std::string_view text = as_text(in);
  const auto next = [&text] {
    const auto nl = text.find('\n');
    std::string part(text.substr(0, nl));
    text = nl == std::string_view::npos ? std::string_view{} : text.substr(nl + 1);
    return part;
  };
  daemon::ApiRequest request;
  request.method = next();
  request.path = next();
  request.authorization = next();
  request.body = std::string(text);
  request.host = "127.0.0.1:8470";
  NullControl control;
  const daemon::Router open{control, std::nullopt, "<html></html>"};
  const daemon::Router guarded{control, std::string("token"), "<html></html>"};
  for (const daemon::Router* router : {&open, &guarded}) {
    const daemon::ApiResponse r = router->handle(request);
    require(r.status == 200 || r.status == 400 || r.status == 401 || r.status == 403 || r.status == 404 ||
            r.status == 405 || r.status == 500);
    if (r.content_type == "application/json") require(nlohmann::json::accept(r.body));
  }
}

}  // namespace ae::fuzz
