// SPDX-License-Identifier: GPL-2.0-or-later
// edutainerd as a real process with one of its two Modbus devices answering garbage: the knee's
// unit (edutainer-sim behind ModbusTcpProxy) answers with the wrong function code, the wrong
// length, an exception, a truncated frame, or noise then silence. The daemon neither crashes nor
// hangs, logs the device by its address with the reason, shows it unhealthy in /api/v1/state,
// keeps the hand station's show on time, and once the unit answers properly again reconnects and
// replays the show on it.
#include <gtest/gtest.h>
#include <httplib.h>

#include <csignal>
#include <nlohmann/json.hpp>
#include <regex>
#include <thread>

#include "tests/daemon/service/daemon_test_support.h"
#include "tests/support/modbus_tcp_proxy.h"
#include "tests/support/net.h"
#include "tests/support/paths.h"
#include "tests/support/process.h"
#include "tests/support/shared_data.h"

namespace {

using namespace std::chrono_literals;
namespace td = ae::test::daemon;
using ae::test::Child;
using ae::test::ModbusGarbage;

constexpr int kDwellMs = 400;

// The knee on `knee_port` (the proxy), the hand on `hand_port` (a unit of its own), both the
// issue's red-green-blue cycle; the API on `api_port`.
std::string two_station_show(int knee_port, int hand_port, int api_port) {
  std::string text = td::rgb_show(td::modbus_address(knee_port), kDwellMs, 50);
  text = std::regex_replace(text, std::regex("127\\.0\\.0\\.1:0"), "127.0.0.1:" + std::to_string(api_port));
  text += "\n[[station]]\nname = \"hand\"\nlights = [ { address = \"" + td::modbus_address(hand_port) +
          "\", role = \"external\" } ]\nprogram = \"rgb\"\n";
  return text;
}

TEST(ModbusGarbageMangle, EachModeBreaksTheAnswerItsOwnWay) {
  // FC16 answer: tid 7, unit 1, 4 registers confirmed at 0
  const std::vector<std::uint8_t> fc16 = {0, 7, 0, 0, 0, 6, 1, 0x10, 0, 0, 0, 4};
  const std::vector<std::uint8_t> fc04 = {0, 8, 0, 0, 0, 7, 1, 0x04, 4, 0, 'W', 0, 'B'};
  using ae::test::mangle_modbus_reply;
  EXPECT_EQ(mangle_modbus_reply(ModbusGarbage::none, fc16, 0), fc16);
  EXPECT_EQ(mangle_modbus_reply(ModbusGarbage::wrong_function, fc16, 0)[7], 0x0f);
  EXPECT_EQ(mangle_modbus_reply(ModbusGarbage::wrong_function, fc04, 0)[7], 0x03);
  auto shorter = mangle_modbus_reply(ModbusGarbage::wrong_length, fc04, 0);
  EXPECT_EQ(shorter.size(), fc04.size() - 2);
  EXPECT_EQ(shorter[8], 2);
  EXPECT_EQ(shorter[5], 5) << "the MBAP length follows, so the frame itself is well formed";
  EXPECT_EQ(mangle_modbus_reply(ModbusGarbage::wrong_length, fc16, 0)[11], 5);
  const std::vector<std::uint8_t> exception = {0, 7, 0, 0, 0, 3, 1, 0x90, 0x04};
  EXPECT_EQ(mangle_modbus_reply(ModbusGarbage::exception, fc16, 0), exception);
  EXPECT_EQ(mangle_modbus_reply(ModbusGarbage::truncated, fc16, 0).size(), 6U);
  EXPECT_EQ(mangle_modbus_reply(ModbusGarbage::garbage_then_silence, fc16, 0).size(), 12U);
  EXPECT_TRUE(mangle_modbus_reply(ModbusGarbage::garbage_then_silence, fc16, 1).empty());
}

class DaemonGarbage : public ::testing::Test {
 protected:
  void SetUp() override {
    ::unsetenv("NOTIFY_SOCKET");
    const int knee_port = ae::test::free_tcp_port();
    const int hand_port = ae::test::free_tcp_port();
    api_port_ = ae::test::free_tcp_port();
    ASSERT_TRUE(knee_port > 0 && hand_port > 0 && api_port_ > 0);
    knee_sim_ = std::make_unique<Child>(td::modbus_sim_argv(knee_port, knee_log_), std::filesystem::path{},
                                        dir_ / "knee-sim.err");
    hand_sim_ = std::make_unique<Child>(td::modbus_sim_argv(hand_port, hand_log_), std::filesystem::path{},
                                        dir_ / "hand-sim.err");
    ASSERT_TRUE(ae::test::wait_for_port(knee_port)) << knee_sim_->err();
    ASSERT_TRUE(ae::test::wait_for_port(hand_port)) << hand_sim_->err();
    proxy_ = std::make_unique<ae::test::ModbusTcpProxy>(knee_port);
    ASSERT_GT(proxy_->port(), 0);
    knee_address_ = "127.0.0.1:" + std::to_string(proxy_->port());
    td::write_file(show_, two_station_show(proxy_->port(), hand_port, api_port_));
    daemon_ = std::make_unique<Child>(
        std::vector<std::string>{ae::test::executable("edutainerd").string(), "--config", show_.string(),
                                 "--devices-dir", ae::test::source_path("configs/devices").string()},
        std::filesystem::path{}, dir_ / "d.err");
    ASSERT_TRUE(ae::test::wait_for_port(api_port_)) << daemon_->err();
    client_ = std::make_unique<httplib::Client>("127.0.0.1", api_port_);
    client_->set_connection_timeout(2, 0);
    client_->set_read_timeout(2, 0);  // a daemon that hangs fails here, not at the ctest timeout
  }
  void TearDown() override {
    if (!daemon_) return;
    ::kill(daemon_->pid(), SIGTERM);
    EXPECT_EQ(daemon_->wait(10s), 0) << daemon_->err();
  }

  nlohmann::json state() {
    auto r = client_->Get("/api/v1/state");
    if (!r || r->status != 200) return {};
    return nlohmann::json::parse(r->body, nullptr, false);
  }
  nlohmann::json device(int station) {
    const auto s = state();
    if (!s.contains("stations")) return {};
    return s["stations"][station]["devices"][0];
  }
  std::string health(int station) {
    const auto d = device(station);
    return d.contains("health") ? d["health"].get<std::string>() : "";
  }

  ae::test::TempDir dir_;
  std::filesystem::path show_ = dir_ / "show.toml";
  std::filesystem::path knee_log_ = dir_ / "knee.jsonl";
  std::filesystem::path hand_log_ = dir_ / "hand.jsonl";
  int api_port_ = 0;
  std::string knee_address_;
  std::unique_ptr<Child> knee_sim_, hand_sim_, daemon_;
  std::unique_ptr<ae::test::ModbusTcpProxy> proxy_;
  std::unique_ptr<httplib::Client> client_;
};

class DaemonGarbageE2e : public DaemonGarbage, public ::testing::WithParamInterface<ModbusGarbage> {};

std::size_t edge_count(const std::filesystem::path& log) { return td::rising_edges(td::read_light_log(log)).size(); }

TEST_P(DaemonGarbageE2e, TheDeviceIsMarkedUnhealthyTheOtherStationRunsOnAndItRecovers) {
  const ModbusGarbage garbage = GetParam();
  ASSERT_TRUE(td::eventually([&] { return health(0) == "ok" && health(1) == "ok"; }, 5s)) << daemon_->err();

  proxy_->set(garbage);
  const std::size_t hand_before = edge_count(hand_log_);
  // Unhealthy in the state, with an error that names the device.
  ASSERT_TRUE(td::eventually([&] { return health(0) == "degraded" || health(0) == "disconnected"; }, 5s))
      << state().dump() << daemon_->err();
  const auto knee = device(0);
  const std::string error = knee["last_error"].get<std::string>();
  EXPECT_NE(error.find(knee_address_), std::string::npos) << error;
  EXPECT_GE(knee["errors"].get<int>(), 1);
  // ... and in the log: a warning naming the light by its address, with the reason.
  const std::string logged = "<4>light modbus-tcp://" + knee_address_;
  ASSERT_TRUE(td::eventually([&] { return daemon_->err().find(logged) != std::string::npos; }, 3s)) << daemon_->err();
  // libmodbus reads a frame by its function code: noise whose "function" announces a long
  // answer, like a truncated frame, ends in the response timeout.
  const char* reason = garbage == ModbusGarbage::exception ? "exception response"
                       : garbage == ModbusGarbage::truncated || garbage == ModbusGarbage::garbage_then_silence
                           ? "timeout"
                           : "malformed reply";
  const std::regex said(logged + "/1: (degraded|disconnected) \\(failed to write [^\n]*\\(" + reason + "\\)\\)");
  EXPECT_TRUE(std::regex_search(daemon_->err(), said)) << "expected \"" << reason << "\": " << daemon_->err();

  // Keep it broken for three of the hand's steps: the hand's show goes on, on time.
  std::this_thread::sleep_for(std::chrono::milliseconds(3 * kDwellMs + 200));
  EXPECT_GT(proxy_->mangled(), 0) << "the daemon kept talking to the broken unit";
  EXPECT_TRUE(daemon_->running()) << daemon_->err();
  EXPECT_EQ(health(1), "ok") << state().dump();
  auto hand_edges = td::rising_edges(td::read_light_log(hand_log_));
  ASSERT_GE(hand_edges.size(), hand_before + 3) << ae::test::read_text(hand_log_);
  hand_edges.erase(hand_edges.begin(),
                   hand_edges.begin() + static_cast<std::ptrdiff_t>(std::max<std::size_t>(hand_before, 1) - 1));
  for (std::size_t i = 0; i + 1 < hand_edges.size(); ++i) {
    EXPECT_EQ(hand_edges[i + 1].second, (hand_edges[i].second + 1) % 3);
    // A hand stalled behind the knee's broken unit would lose a whole response timeout (0.5 s and
    // more); the emulator's own observation of each write jitters by tens of ms on a loaded machine
    // (seen: 0.422 then 0.378 s, the grid kept), so the bar is a quarter of a step.
    EXPECT_NEAR(hand_edges[i + 1].first - hand_edges[i].first, kDwellMs / 1000.0, kDwellMs / 4000.0)
        << "the hand's step timing while the knee's unit answers garbage";
  }

  // The unit answers properly again: reconnect (backoff from 0.5 s), health back, show replayed.
  proxy_->set(ModbusGarbage::none);
  const std::size_t knee_before = edge_count(knee_log_);
  ASSERT_TRUE(td::eventually([&] { return health(0) == "ok"; }, 8s)) << state().dump() << daemon_->err();
  EXPECT_NE(daemon_->err().find("<6>light modbus-tcp://" + knee_address_), std::string::npos)
      << "the recovery is logged: " << daemon_->err();
  ASSERT_TRUE(td::eventually([&] { return edge_count(knee_log_) >= knee_before + 2; }, 3s))
      << "the knee's show goes on after the recovery: " << ae::test::read_text(knee_log_);
  EXPECT_TRUE(daemon_->running());
}

INSTANTIATE_TEST_SUITE_P(Garbage, DaemonGarbageE2e,
                         ::testing::Values(ModbusGarbage::wrong_function, ModbusGarbage::wrong_length,
                                           ModbusGarbage::exception, ModbusGarbage::truncated,
                                           ModbusGarbage::garbage_then_silence),
                         [](const auto& p) { return std::string(ae::test::to_string(p.param)); });

// Shutting down while the unit is silent: bounded (the safe state cannot be confirmed there).
TEST_F(DaemonGarbage, StopsWithinItsBoundWhileADeviceIsSilent) {
  ASSERT_TRUE(td::eventually([&] { return health(0) == "ok"; }, 5s)) << daemon_->err();
  proxy_->set(ModbusGarbage::garbage_then_silence);
  ASSERT_TRUE(td::eventually([&] { return health(0) != "ok"; }, 5s)) << state().dump();
  const auto t0 = std::chrono::steady_clock::now();
  ::kill(daemon_->pid(), SIGTERM);
  EXPECT_EQ(daemon_->wait(10s), 0) << daemon_->err();
  EXPECT_LT(std::chrono::steady_clock::now() - t0, 6s) << "safe fade + stop_timeout";
  daemon_.reset();
}

}  // namespace
