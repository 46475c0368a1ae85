// SPDX-License-Identifier: GPL-2.0-or-later
// edutainerctl's daemon commands (controller/cli/daemon_commands.h) against a real HttpApi over
// a FakeControl: what they send, what they print, their exit codes. The test links both sides;
// edutainerctl itself links no daemon code (it only speaks JSON).
#include <sys/stat.h>

#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "common/exit_codes.h"
#include "controller/cli/daemon_commands.h"
#include "daemon/api/http_api.h"
#include "tests/daemon/api/fake_control.h"
#include "tests/support/net.h"
#include "tests/support/shared_data.h"

namespace ae::controller::cli {
namespace {

using daemon::test::FakeControl;

struct Ctl : ::testing::Test {
  FakeControl control;
  std::unique_ptr<daemon::HttpApi> api;
  DaemonArgs args;
  std::ostringstream out, err;

  void start(std::optional<std::filesystem::path> token_file = std::nullopt) {
    show::ApiConfig c;
    c.listen = "127.0.0.1:0";
    c.token_file = std::move(token_file);
    api = std::make_unique<daemon::HttpApi>(control, c);
    auto s = api->start();
    ASSERT_TRUE(s.ok()) << s.error().message();
    args.api = "http://" + api->address();
  }
  void SetUp() override { start(); }
};

TEST_F(Ctl, StatusPrintsATable) {
  control.set_health("skull", "failing", "connection refused");
  ASSERT_EQ(run_status(args, out, err), kExitOk) << err.str();
  const std::string table = out.str();
  EXPECT_NE(table.find("STATION"), std::string::npos) << table;
  EXPECT_NE(table.find("knee"), std::string::npos) << table;
  EXPECT_NE(table.find("bones"), std::string::npos) << table;
  EXPECT_NE(table.find("1 of 1 failing: sim:knee failing: connection refused"), std::string::npos) << table;
}

TEST_F(Ctl, RevealSendsTheRequest) {
  RevealArgs r;
  r.station = "knee";
  r.rgb = "10,20,30";
  r.hold_ms = 2500;
  ASSERT_EQ(run_reveal(args, r, out, err), kExitOk) << err.str();
  const auto calls = control.calls();
  ASSERT_EQ(calls.size(), 1u);
  EXPECT_EQ(calls[0].station, "knee");
  EXPECT_EQ(*calls[0].reveal.rgb, (std::array<int, 3>{10, 20, 30}));
  EXPECT_EQ(calls[0].reveal.hold, std::chrono::milliseconds{2500});
  out.str("");
  ASSERT_EQ(run_status(args, out, err), kExitOk);
  EXPECT_NE(out.str().find("rgb 10,20,30"), std::string::npos) << out.str();
}

TEST_F(Ctl, CycleAndBlackout) {
  ASSERT_EQ(run_cycle(args, "skull", out, err), kExitOk) << err.str();
  ASSERT_EQ(run_blackout(args, out, err), kExitOk) << err.str();
  const auto calls = control.calls();
  ASSERT_EQ(calls.size(), 2u);
  EXPECT_EQ(calls[0].what, "cycle");
  EXPECT_EQ(calls[0].station, "skull");
  EXPECT_EQ(calls[1].what, "blackout");
  out.str("");
  ASSERT_EQ(run_status(args, out, err), kExitOk);
  EXPECT_NE(out.str().find("BLACKOUT"), std::string::npos) << out.str();
}

TEST_F(Ctl, UnknownStationIs2WithTheDaemonsMessage) {
  EXPECT_EQ(run_cycle(args, "kneee", out, err), kExitUsage);
  EXPECT_NE(err.str().find("404"), std::string::npos) << err.str();
  EXPECT_NE(err.str().find("unknown station \"kneee\""), std::string::npos) << err.str();
}

TEST_F(Ctl, StationNamesAreEncoded) {
  EXPECT_EQ(run_cycle(args, "kn/ee x", out, err), kExitUsage);  // one unknown name, not another route
  ASSERT_EQ(control.calls().size(), 1u);
  EXPECT_EQ(control.calls()[0].station, "kn/ee x");
}

TEST_F(Ctl, NoDaemonIs1NamingTheUrl) {
  const int port = ae::test::free_tcp_port();
  args.api = "http://127.0.0.1:" + std::to_string(port);
  EXPECT_EQ(run_status(args, out, err), kExitFailure);
  EXPECT_NE(err.str().find(args.api), std::string::npos) << err.str();
  EXPECT_NE(err.str().find("is it running"), std::string::npos) << err.str();
}

TEST_F(Ctl, BadFlagsAre2AndSendNothing) {
  const auto refused = [&](RevealArgs r, const std::string& needle) {
    std::ostringstream o, e;
    EXPECT_EQ(run_reveal(args, r, o, e), kExitUsage) << needle;
    EXPECT_NE(e.str().find(needle), std::string::npos) << e.str();
  };
  RevealArgs none;
  none.station = "knee";
  refused(none, "exactly one of");
  RevealArgs two = none;
  two.light = "red";
  two.structure = "bones";
  refused(two, "exactly one of");
  for (const char* rgb : {"256,0,0", "1,2", "1,2,3,4", "-1,0,0", "a,b,c", "", "1,,2", "1e3,0,0"}) {
    RevealArgs r = none;
    r.rgb = rgb;
    refused(r, "--rgb");
  }
  RevealArgs light = none;
  light.light = "purple";
  refused(light, "--light \"purple\"");
  for (long long hold : {0LL, -1LL, 86'400'001LL, -9'223'372'036'854'775'807LL}) {
    RevealArgs r = none;
    r.light = "red";
    r.hold_ms = hold;
    refused(r, "--hold-ms");
  }
  RevealArgs nameless;
  nameless.light = "red";
  refused(nameless, "STATION");
  EXPECT_TRUE(control.calls().empty());
}

TEST_F(Ctl, BadApiUrlsAre2) {
  for (const char* url :
       {"127.0.0.1:8470", "ftp://127.0.0.1", "http://", "http://127.0.0.1:0", "http://127.0.0.1:99999",
        "http://127.0.0.1:84x", "http://127.0.0.1:8470/api", "http://user@127.0.0.1", "http://[::1"}) {
    std::ostringstream o, e;
    DaemonArgs a;
    a.api = url;
    EXPECT_EQ(run_status(a, o, e), kExitUsage) << url;
    EXPECT_NE(e.str().find("--api"), std::string::npos) << e.str();
  }
  EXPECT_TRUE(check_api_url("http://127.0.0.1:8470/").ok());
  EXPECT_TRUE(check_api_url("http://[::1]:8470").ok());
  EXPECT_TRUE(check_api_url("http://museum-pc").ok());
}

TEST(CtlToken, SendsTheTokenFromItsFile) {
  ae::test::TempDir dir;
  const auto file = dir.path() / "token";
  std::ofstream(file) << "s3cret\n";
  ::chmod(file.c_str(), 0600);
  FakeControl control;
  show::ApiConfig c;
  c.listen = "127.0.0.1:0";
  c.token_file = file;
  daemon::HttpApi api{control, c};
  ASSERT_TRUE(api.start().ok());
  DaemonArgs args;
  args.api = "http://" + api.address();
  std::ostringstream out, err;
  EXPECT_EQ(run_blackout(args, out, err), kExitUsage);  // 401 without it
  EXPECT_NE(err.str().find("401"), std::string::npos) << err.str();
  args.token_file = file;
  EXPECT_EQ(run_blackout(args, out, err), kExitOk) << err.str();
  args.token_file = dir.path() / "missing";
  EXPECT_EQ(run_blackout(args, out, err), kExitUsage);
  EXPECT_NE(err.str().find("--token-file"), std::string::npos) << err.str();
  args.token_file = dir.path();
  EXPECT_EQ(run_blackout(args, out, err), kExitUsage);
}

TEST(CtlFormat, StatusOfOddStatesNeverThrows) {
  for (const char* text : {"{}", "[]", "null", R"({"stations": 5})", R"({"stations": [5, {"name": 7}]})",
                           R"({"stations": [{"name": "a", "devices": [{"health": "ok"}, 3]}]})"}) {
    const std::string table = format_status(nlohmann::json::parse(text));
    EXPECT_NE(table.find("STATION"), std::string::npos) << text;
  }
}

}  // namespace
}  // namespace ae::controller::cli
