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
    const auto text = std::regex_replace(td::rgb_show(td::modbus_address(sim_port_), 400, 50),
                                         std::regex("127\\.0\\.0\\.1:0"), "127.0.0.1:" + std::to_string(api_port_));
    td::write_file(show_, text);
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

}  // namespace
