// SPDX-License-Identifier: GPL-2.0-or-later
// edutainerd's HTTP API as a client sees it, with the show on `edutainer-sim modbus`: a reveal
// reaches the emulated device, the state shows it, bad requests answer without disturbing the
// show, and a device lost and restarted shows in its health.
#include <gtest/gtest.h>
#include <httplib.h>

#include <csignal>
#include <nlohmann/json.hpp>
#include <regex>
#include <thread>

#include "tests/daemon/service/daemon_test_support.h"
#include "tests/support/net.h"
#include "tests/support/paths.h"
#include "tests/support/process.h"
#include "tests/support/shared_data.h"

namespace {

using namespace std::chrono_literals;
namespace td = ae::test::daemon;
using ae::test::Child;

class DaemonApiE2e : public ::testing::Test {
 protected:
  void SetUp() override {
    ::unsetenv("NOTIFY_SOCKET");
    sim_port_ = ae::test::free_tcp_port();
    api_port_ = ae::test::free_tcp_port();
    ASSERT_GT(sim_port_, 0);
    ASSERT_GT(api_port_, 0);
    sim_ = std::make_unique<Child>(td::modbus_sim_argv(sim_port_, log_), std::filesystem::path{}, dir_ / "sim.err");
    ASSERT_TRUE(ae::test::wait_for_port(sim_port_));
    td::write_file(show_, show_listening_on("127.0.0.1:" + std::to_string(api_port_)));
    daemon_ = std::make_unique<Child>(
        std::vector<std::string>{ae::test::executable("edutainerd").string(), "--config", show_.string(),
                                 "--devices-dir", ae::test::source_path("configs/devices").string()},
        std::filesystem::path{}, dir_ / "d.err");
    ASSERT_TRUE(ae::test::wait_for_port(api_port_)) << daemon_->err();
    client_ = std::make_unique<httplib::Client>("127.0.0.1", api_port_);
    client_->set_read_timeout(5, 0);
  }
  void TearDown() override {
    if (daemon_) {
      ::kill(daemon_->pid(), SIGTERM);
      EXPECT_EQ(daemon_->wait(10s), 0) << daemon_->err();
    }
  }
  /// The show on the simulator with its API on `listen` (line 2 of the file), `extra` in [api].
  std::string show_listening_on(const std::string& listen, const std::string& extra = "") const {
    return std::regex_replace(td::rgb_show(td::modbus_address(sim_port_), 400, 50), std::regex("127\\.0\\.0\\.1:0\""),
                              listen + "\"" + extra);
  }
  nlohmann::json state() {
    auto r = client_->Get("/api/v1/state");
    if (!r || r->status != 200) return {};
    return nlohmann::json::parse(r->body, nullptr, false);
  }
  std::string health() {
    const auto s = state();
    if (!s.contains("stations")) return "";
    return s["stations"][0]["devices"][0]["health"].get<std::string>();
  }

  ae::test::TempDir dir_;
  std::filesystem::path show_ = dir_ / "show.toml";
  std::filesystem::path log_ = dir_ / "light.jsonl";
  int sim_port_ = 0, api_port_ = 0;
  std::unique_ptr<Child> sim_, daemon_;
  std::unique_ptr<httplib::Client> client_;
};

TEST_F(DaemonApiE2e, ARevealReachesTheDeviceAndTheStateSaysSo) {
  ASSERT_TRUE(td::eventually([&] { return health() == "ok"; }, 5s)) << daemon_->err();
  auto r = client_->Post("/api/v1/stations/knee/reveal", R"({"light": "blue", "hold_ms": 5000})", "application/json");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 200) << r->body;
  const auto s = state();
  EXPECT_EQ(s["stations"][0]["light"], "blue");
  EXPECT_EQ(s["stations"][0]["source"], "operator");
  // the emulated device shows blue alone (after the override fade), and keeps it past a dwell
  EXPECT_TRUE(td::eventually(
      [&] {
        const auto lines = td::read_light_log(log_);
        return !lines.empty() && lines.back().b == 1.0 && lines.back().r == 0.0 && lines.back().g == 0.0;
      },
      3s))
      << ae::test::read_text(log_);
  std::this_thread::sleep_for(600ms);
  const auto lines = td::read_light_log(log_);
  ASSERT_FALSE(lines.empty());
  EXPECT_EQ(lines.back().b, 1.0);
  EXPECT_EQ(lines.back().r + lines.back().g, 0.0);

  // hostile requests: answered, the show undisturbed
  r = client_->Post("/api/v1/stations/nope/reveal", R"({"light": "blue"})", "application/json");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 404);
  r = client_->Post("/api/v1/stations/knee/reveal", "{not json", "application/json");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 400);
  r = client_->Post("/api/v1/stations/knee/reveal", R"({"light": "ultraviolet"})", "application/json");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 400);
  EXPECT_EQ(state()["stations"][0]["light"], "blue");

  r = client_->Post("/api/v1/stations/knee/cycle", "{}", "application/json");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 200) << r->body;
  EXPECT_EQ(state()["stations"][0]["source"], "show");
}

TEST_F(DaemonApiE2e, ABrokenReloadOverTheApiKeepsTheShowAndIsReported) {
  td::write_file(show_, td::broken_show());
  auto r = client_->Post("/api/v1/reload", "{}", "application/json");
  ASSERT_TRUE(r);
  EXPECT_GE(r->status, 400) << r->body;
  EXPECT_NE(r->body.find("show.toml:7"), std::string::npos) << r->body;
  const auto s = state();
  EXPECT_EQ(s["reload"]["ok"], false);
  EXPECT_EQ(s["stations"][0]["program"], "rgb");
  EXPECT_TRUE(daemon_->running());
}

TEST_F(DaemonApiE2e, ALostDeviceShowsInItsHealthAndRecovers) {
  ASSERT_TRUE(td::eventually([&] { return health() == "ok"; }, 5s)) << daemon_->err();
  sim_->kill();
  ASSERT_TRUE(td::eventually([&] { return health() == "disconnected"; }, 5s)) << state().dump();
  const auto s = state();
  EXPECT_NE(s["stations"][0]["devices"][0]["last_error"].get<std::string>().find("127.0.0.1"), std::string::npos)
      << s.dump();
  EXPECT_GE(s["stations"][0]["devices"][0]["errors"].get<int>(), 1);
  sim_->start();
  ASSERT_TRUE(ae::test::wait_for_port(sim_port_));
  EXPECT_TRUE(td::eventually([&] { return health() == "ok"; }, 6s)) << state().dump();
}

// SIGHUP with a new [api] listen: a busy address and one not on this machine are refused (the
// old listener and the show kept, the log and the state naming show.toml:2 and api.listen); a
// free one moves the API there, the old port stops accepting, and the show never stopped.
TEST_F(DaemonApiE2e, AReloadThatMovesTheApiRebindsOnlyWhenTheNewAddressBinds) {
  ASSERT_TRUE(td::eventually([&] { return health() == "ok"; }, 5s)) << daemon_->err();
  httplib::Server squatter;  // holds a loopback port: busy
  const int busy = squatter.bind_to_any_port("127.0.0.1");
  ASSERT_GT(busy, 0);
  const auto reload_fails = [&](const std::string& listen, const std::string& extra, const std::string& why) {
    const auto failures = [&] { return td::count(daemon_->err(), "<3>reload failed"); };
    const std::size_t before = failures();
    td::write_file(show_, show_listening_on(listen, extra));
    ::kill(daemon_->pid(), SIGHUP);
    ASSERT_TRUE(td::eventually([&] { return failures() > before; }, 5s)) << daemon_->err();
    const std::string log = daemon_->err().substr(daemon_->err().rfind("<3>reload failed"));
    EXPECT_NE(log.find("show.toml:2:"), std::string::npos) << log;
    EXPECT_NE(log.find("api.listen: the API cannot listen on " + listen), std::string::npos) << log;
    EXPECT_NE(log.find(why), std::string::npos) << log;
    EXPECT_NE(log.find("the API stays on 127.0.0.1:" + std::to_string(api_port_)), std::string::npos) << log;
    const auto s = state();  // still on the old port
    ASSERT_TRUE(s.contains("reload")) << daemon_->err();
    EXPECT_EQ(s["reload"]["ok"], false);
    EXPECT_NE(s["reload"]["message"].get<std::string>().find("api.listen"), std::string::npos) << s.dump();
    EXPECT_EQ(s["stations"][0]["program"], "rgb");
  };
  reload_fails("127.0.0.1:" + std::to_string(busy), "", "Address already in use");
  // TEST-NET-1 (RFC 5737) is on no interface here: the bind fails, nothing is sent anywhere.
  const auto token = dir_ / "token";
  td::write_file(token, "s3cret\n");
  std::filesystem::permissions(token, std::filesystem::perms::owner_read | std::filesystem::perms::owner_write);
  reload_fails("192.0.2.1:8470", "\ntoken_file = \"token\"", "Cannot assign requested address");

  const int moved = ae::test::free_tcp_port();
  ASSERT_GT(moved, 0);
  const std::size_t lines_before = td::read_light_log(log_).size();
  td::write_file(show_, show_listening_on("127.0.0.1:" + std::to_string(moved)));
  ::kill(daemon_->pid(), SIGHUP);
  ASSERT_TRUE(td::eventually([&] { return daemon_->err().find("<6>reloaded") != std::string::npos; }, 5s))
      << daemon_->err();
  EXPECT_NE(daemon_->err().find("API and staff page now on http://127.0.0.1:" + std::to_string(moved) + "/"),
            std::string::npos)
      << daemon_->err();
  httplib::Client there("127.0.0.1", moved);
  there.set_read_timeout(5, 0);
  auto r = there.Get("/api/v1/state");
  ASSERT_TRUE(r) << daemon_->err();
  EXPECT_EQ(r->status, 200);
  const auto s = nlohmann::json::parse(r->body, nullptr, false);
  EXPECT_EQ(s["reload"]["ok"], true) << r->body;
  EXPECT_EQ(s["stations"][0]["devices"][0]["health"], "ok") << r->body;
  EXPECT_TRUE(td::eventually([&] { return !ae::test::tcp_port_open(api_port_); }, 5s))
      << "the old port stops accepting";
  EXPECT_TRUE(td::eventually([&] { return td::read_light_log(log_).size() > lines_before + 2; }, 3s))
      << "the show runs on";

  // POST /api/v1/reload on the new port moves it back: answered over the old connection.
  td::write_file(show_, show_listening_on("127.0.0.1:" + std::to_string(api_port_)));
  r = there.Post("/api/v1/reload", "{}", "application/json");
  ASSERT_TRUE(r) << daemon_->err();
  EXPECT_EQ(r->status, 200) << r->body;
  EXPECT_TRUE(td::eventually([&] { return health() == "ok"; }, 5s)) << "back on the first port: " << daemon_->err();
}

}  // namespace
