// SPDX-License-Identifier: GPL-2.0-or-later
// The API's routes as a pure function: every status the contract names, without a socket.
#include <gtest/gtest.h>

#include <stdexcept>

#include "daemon/api/routes.h"
#include "tests/daemon/api/fake_control.h"

namespace ae::daemon {
namespace {

using test::FakeControl;

ApiRequest req(std::string method, std::string path, std::string body = {}) {
  ApiRequest r;
  r.method = std::move(method);
  r.path = std::move(path);
  r.body = std::move(body);
  r.host = "127.0.0.1:8470";
  return r;
}

nlohmann::json json_of(const ApiResponse& r) {
  EXPECT_EQ(r.content_type, "application/json");
  return nlohmann::json::parse(r.body);
}

struct Routes : ::testing::Test {
  FakeControl control;
  Router router{control, std::nullopt, "<html>staff</html>"};
};

TEST_F(Routes, ServesTheStaffPageAndState) {
  auto page = router.handle(req("GET", "/"));
  EXPECT_EQ(page.status, 200);
  EXPECT_EQ(page.content_type, "text/html; charset=utf-8");
  EXPECT_EQ(page.body, "<html>staff</html>");
  auto state = router.handle(req("GET", "/api/v1/state"));
  EXPECT_EQ(state.status, 200);
  EXPECT_EQ(json_of(state)["stations"][0]["name"], "knee");
}

TEST_F(Routes, RevealReachesControl) {
  auto r = router.handle(req("POST", "/api/v1/stations/knee/reveal", R"({"light": "blue", "hold_ms": 3000})"));
  EXPECT_EQ(r.status, 200) << r.body;
  EXPECT_EQ(json_of(r)["ok"], true);
  const auto calls = control.calls();
  ASSERT_EQ(calls.size(), 1u);
  EXPECT_EQ(calls[0].what, "reveal");
  EXPECT_EQ(calls[0].station, "knee");
  EXPECT_EQ(calls[0].reveal.light, "blue");
  EXPECT_EQ(calls[0].reveal.hold, std::chrono::milliseconds{3000});
}

TEST_F(Routes, CycleBlackoutReload) {
  EXPECT_EQ(router.handle(req("POST", "/api/v1/stations/skull/cycle")).status, 200);
  EXPECT_EQ(router.handle(req("POST", "/api/v1/blackout")).status, 200);
  EXPECT_EQ(router.handle(req("POST", "/api/v1/reload")).status, 200);
  const auto calls = control.calls();
  ASSERT_EQ(calls.size(), 3u);
  EXPECT_EQ(calls[0].what, "cycle");
  EXPECT_EQ(calls[0].station, "skull");
  EXPECT_EQ(calls[1].what, "blackout");
  EXPECT_EQ(calls[2].what, "reload");
}

TEST_F(Routes, ReloadErrorIsA400WithTheReason) {
  control.fail_reload_with("show.toml:12: station \"knee\": unknown program \"rbg\"");
  auto r = router.handle(req("POST", "/api/v1/reload"));
  EXPECT_EQ(r.status, 400);
  EXPECT_EQ(json_of(r)["error"], "show.toml:12: station \"knee\": unknown program \"rbg\"");
}

TEST_F(Routes, BadJsonIs400WithAJsonError) {
  for (const char* body : {"", "{", "not json", "[1,2", R"({"light": "purple"})", R"({"rgb": [1, 2, 300]})"}) {
    auto r = router.handle(req("POST", "/api/v1/stations/knee/reveal", body));
    EXPECT_EQ(r.status, 400) << body;
    EXPECT_TRUE(json_of(r)["error"].is_string()) << body;
  }
  EXPECT_TRUE(control.calls().empty());  // nothing of it reached the show
}

TEST_F(Routes, UnknownStationOrStructureFromControl) {
  auto station = router.handle(req("POST", "/api/v1/stations/kneee/reveal", R"({"light": "red"})"));
  EXPECT_EQ(station.status, 404);
  EXPECT_NE(json_of(station)["error"].get<std::string>().find("kneee"), std::string::npos);
  EXPECT_EQ(router.handle(req("POST", "/api/v1/stations/kneee/cycle")).status, 404);
  auto structure = router.handle(req("POST", "/api/v1/stations/knee/reveal", R"({"structure": "liver"})"));
  EXPECT_EQ(structure.status, 400);
}

TEST_F(Routes, UnknownRoutesAre404) {
  for (const char* path : {"/api/v1/nope", "/api/v2/state", "/api/v1/stations/knee", "/api/v1/stations/knee/",
                           "/api/v1/stations//reveal", "/api/v1/stations/knee/reveal/x", "/api/v1/stations/knee/dance",
                           "/favicon.ico", "/api", "/../etc/passwd", ""}) {
    auto r = router.handle(req("GET", path));
    EXPECT_EQ(r.status, 404) << path;
    EXPECT_TRUE(json_of(r)["error"].is_string()) << path;
  }
}

TEST_F(Routes, WrongMethodsAre405WithAllow) {
  const std::pair<const char*, const char*> cases[] = {{"POST", "/api/v1/state"},
                                                       {"DELETE", "/api/v1/state"},
                                                       {"GET", "/api/v1/blackout"},
                                                       {"GET", "/api/v1/reload"},
                                                       {"GET", "/api/v1/stations/knee/reveal"},
                                                       {"PUT", "/api/v1/stations/knee/cycle"},
                                                       {"POST", "/"}};
  for (const auto& [method, path] : cases) {
    auto r = router.handle(req(method, path));
    EXPECT_EQ(r.status, 405) << method << " " << path;
    EXPECT_FALSE(r.allow.empty());
    EXPECT_TRUE(json_of(r)["error"].is_string());
  }
  EXPECT_TRUE(control.calls().empty());
}

TEST_F(Routes, ForeignOriginsMayNotCommand) {
  auto r = req("POST", "/api/v1/blackout");
  r.origin = "http://evil.example";
  EXPECT_EQ(router.handle(r).status, 403);
  EXPECT_TRUE(control.calls().empty());
  r.origin = "http://127.0.0.1:8470";  // the staff page itself
  EXPECT_EQ(router.handle(r).status, 200);
  auto get = req("GET", "/api/v1/state");
  get.origin = "http://evil.example";  // reading is guarded by the browser's same-origin rule
  EXPECT_EQ(router.handle(get).status, 200);
}

TEST_F(Routes, HostileBytesInPathsStillGiveJson) {
  auto r = router.handle(req("POST", std::string("/api/v1/stations/\xff\xfe\x00x/cycle", 27)));
  EXPECT_EQ(r.status, 404);
  EXPECT_TRUE(nlohmann::json::accept(r.body)) << r.body;
}

TEST_F(Routes, StationNamesArePercentDecodedAfterSplitting) {
  EXPECT_EQ(router.handle(req("POST", "/api/v1/stations/kn%2Fee%20x/cycle")).status, 404);
  EXPECT_EQ(router.handle(req("POST", "/api/v1/stations/kn%65e/cycle")).status, 200);
  const auto calls = control.calls();
  ASSERT_EQ(calls.size(), 2u);
  EXPECT_EQ(calls[0].station, "kn/ee x");
  EXPECT_EQ(calls[1].station, "knee");
  EXPECT_EQ(percent_decode("100%"), "100%");
  EXPECT_EQ(percent_decode("%zz%4"), "%zz%4");
  EXPECT_EQ(percent_decode("%41%62"), "Ab");
}

struct ThrowingControl : FakeControl {
  nlohmann::json state() override { throw std::runtime_error("boom"); }
};

TEST(RoutesErrors, AThrowingControlIs500) {
  ThrowingControl control;
  Router router{control, std::nullopt, ""};
  auto r = router.handle(req("GET", "/api/v1/state"));
  EXPECT_EQ(r.status, 500);
  EXPECT_NE(r.body.find("boom"), std::string::npos);
}

TEST(RoutesErrors, ErrorKindsMapToStatuses) {
  EXPECT_EQ(http_status_for(ErrorKind::not_found), 404);
  EXPECT_EQ(http_status_for(ErrorKind::invalid_input), 400);
  EXPECT_EQ(http_status_for(ErrorKind::failed), 500);
  EXPECT_EQ(http_status_for(ErrorKind::device_gone), 500);
  EXPECT_EQ(http_status_for(ErrorKind::timeout), 500);
}

TEST(RoutesToken, ApiNeedsTheBearerTokenThePageDoesNot) {
  FakeControl control;
  Router router{control, std::string("s3cret"), "page"};
  EXPECT_EQ(router.handle(req("GET", "/")).status, 200);
  auto none = router.handle(req("GET", "/api/v1/state"));
  EXPECT_EQ(none.status, 401);
  EXPECT_TRUE(none.want_credentials);
  for (const char* wrong :
       {"Bearer s3cre", "Bearer s3cret ", "Bearer S3cret", "Basic s3cret", "s3cret", "Bearer ", "Bearers3cret"}) {
    auto r = req("POST", "/api/v1/blackout");
    r.authorization = wrong;
    EXPECT_EQ(router.handle(r).status, 401) << wrong;
  }
  EXPECT_TRUE(control.calls().empty());
  auto right = req("POST", "/api/v1/blackout");
  right.authorization = "Bearer s3cret";
  EXPECT_EQ(router.handle(right).status, 200);
  right.authorization = "bearer s3cret";  // the scheme is case-insensitive
  EXPECT_EQ(router.handle(right).status, 200);
}

TEST(RoutesToken, BearerMatchesExactly) {
  EXPECT_TRUE(bearer_matches("Bearer abc", "abc"));
  EXPECT_FALSE(bearer_matches("Bearer abd", "abc"));
  EXPECT_FALSE(bearer_matches("Bearer abc", ""));
  EXPECT_FALSE(bearer_matches("", "abc"));
  EXPECT_FALSE(bearer_matches("Bearer_abc", "abc"));
}

}  // namespace
}  // namespace ae::daemon
