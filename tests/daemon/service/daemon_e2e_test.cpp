// SPDX-License-Identifier: GPL-2.0-or-later
// edutainerd as a real process: the minimal show on `edutainer-sim modbus` over TCP (the
// simulator's light log is the record) and on sim: lights, systemd notify through a fake
// NOTIFY_SOCKET, reload (broken and a burst of 100), the simulator killed and restarted mid-show,
// broken configs at start, SIGTERM to the safe state, and the shipped systemd unit.
#include <gtest/gtest.h>

#include <csignal>
#include <regex>
#include <thread>

#include "tests/daemon/service/daemon_test_support.h"
#include "tests/support/net.h"
#include "tests/support/paths.h"
#include "tests/support/peers.h"
#include "tests/support/process.h"
#include "tests/support/shared_data.h"

namespace {

using namespace std::chrono_literals;
namespace td = ae::test::daemon;
using ae::test::Child;

std::string daemon_exe() { return ae::test::executable("edutainerd").string(); }

std::vector<std::string> daemon_argv(const std::filesystem::path& show) {
  return {daemon_exe(), "--config", show.string(), "--devices-dir", ae::test::source_path("configs/devices").string()};
}

class DaemonE2e : public ::testing::Test {
 protected:
  void SetUp() override {
    ::unsetenv("NOTIFY_SOCKET");
    ::unsetenv("WATCHDOG_USEC");
    ASSERT_TRUE(std::filesystem::exists(daemon_exe())) << daemon_exe();
  }
  ae::test::TempDir dir_;
  std::filesystem::path show_ = dir_ / "show.toml";
};

TEST_F(DaemonE2e, CheckAcceptsTheShowAndRefusesBrokenOnesWithFileAndLine) {
  td::write_file(show_, td::rgb_show("sim:knee", 400, 100));
  auto argv = daemon_argv(show_);
  argv.push_back("--check");
  auto r = ae::test::run(argv, dir_.path(), "check", 10s);
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("ok, 1 station(s), 1 light(s)"), std::string::npos) << r.out;

  td::write_file(show_, td::broken_show());
  r = ae::test::run(argv, dir_.path(), "broken", 10s);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("<3>"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("show.toml:7"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("rbg"), std::string::npos) << r.err;

  for (const std::string& bad : {std::string("missing.toml"), dir_.path().string(), std::string("/dev/null")}) {
    r = ae::test::run({daemon_exe(), "--config", bad, "--check"}, dir_.path(), "bad", 10s);
    EXPECT_EQ(r.code, 2) << bad << ": " << r.err;
  }
  r = ae::test::run({daemon_exe()}, dir_.path(), "noargs", 10s);
  EXPECT_EQ(r.code, 2);
  r = ae::test::run({daemon_exe(), "--config", show_.string(), "--bogus"}, dir_.path(), "bogus", 10s);
  EXPECT_EQ(r.code, 2);
}

TEST_F(DaemonE2e, ABrokenConfigAtStartExits2NamingFileAndLine) {
  td::write_file(show_, td::broken_show());
  const auto r = ae::test::run(daemon_argv(show_), dir_.path(), "start", 10s);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("show.toml:7"), std::string::npos) << r.err;
}

TEST_F(DaemonE2e, NotifiesReadyWatchdogReloadingAndStoppingOnSimLights) {
  td::NotifySocket notify{dir_ / "notify.sock"};
  ASSERT_TRUE(notify.bound());
  td::write_file(show_, td::rgb_show("sim:knee", 400, 40));
  ::setenv("NOTIFY_SOCKET", notify.path().c_str(), 1);
  ::setenv("WATCHDOG_USEC", "200000", 1);
  Child d{daemon_argv(show_), {}, dir_ / "d.err"};
  ::unsetenv("NOTIFY_SOCKET");
  ::unsetenv("WATCHDOG_USEC");
#if AE_HAVE_SYSTEMD
  const auto ready = notify.wait_for("READY=1", 5s);
  ASSERT_TRUE(ready) << d.err();
  EXPECT_NE(ready->find("STATUS=1/1 lights online"), std::string::npos) << *ready;
  EXPECT_TRUE(notify.wait_for("WATCHDOG=1", 2s)) << "the frame loop feeds the watchdog";
  ::kill(d.pid(), SIGHUP);
  const auto reloading = notify.wait_for("RELOADING=1", 5s);
  ASSERT_TRUE(reloading) << d.err();
  EXPECT_TRUE(std::regex_search(*reloading, std::regex("MONOTONIC_USEC=[0-9]+"))) << *reloading;
  EXPECT_TRUE(notify.wait_for("READY=1", 5s)) << "READY=1 follows RELOADING=1";
  ::kill(d.pid(), SIGTERM);
  EXPECT_TRUE(notify.wait_for("STOPPING=1", 5s));
#else
  ::kill(d.pid(), SIGTERM);
#endif
  EXPECT_EQ(d.wait(10s), 0) << d.err();
  EXPECT_NE(d.err().find("<6>stopped"), std::string::npos) << d.err();
}

TEST_F(DaemonE2e, ReloadKeepsTheShowOnABrokenFileAndSurvivesABurstOf100) {
  td::write_file(show_, td::rgb_show("sim:knee", 400, 40));
  Child d{daemon_argv(show_), {}, dir_ / "d.err"};
  ASSERT_TRUE(td::eventually([&] { return d.err().find("<6>ready") != std::string::npos; }, 5s)) << d.err();
  td::write_file(show_, td::broken_show());
  ::kill(d.pid(), SIGHUP);
  ASSERT_TRUE(td::eventually([&] { return d.err().find("<3>reload failed") != std::string::npos; }, 5s)) << d.err();
  EXPECT_NE(d.err().find("show.toml:7"), std::string::npos) << d.err();
  EXPECT_TRUE(d.running());

  td::write_file(show_, td::rgb_show("sim:knee", 500, 40));
  for (int i = 0; i < 100; ++i) ::kill(d.pid(), SIGHUP);
  ASSERT_TRUE(td::eventually([&] { return d.err().find("<6>reloaded") != std::string::npos; }, 5s)) << d.err();
  std::this_thread::sleep_for(200ms);
  EXPECT_TRUE(d.running()) << d.err();
  ::kill(d.pid(), SIGINT);
  EXPECT_EQ(d.wait(10s), 0) << d.err();
}

TEST_F(DaemonE2e, TheRgbShowOnTheModbusSimIsPureAndOnTime) {
  const int port = ae::test::free_tcp_port();
  ASSERT_GT(port, 0);
  const auto log = dir_ / "light.jsonl";
  Child sim{td::modbus_sim_argv(port, log), {}, dir_ / "sim.err"};
  ASSERT_TRUE(ae::test::wait_for_port(port)) << sim.err();
  constexpr int kDwell = 400;
  td::write_file(show_, td::rgb_show(td::modbus_address(port), kDwell, 60, "safe_fade_ms = 200\n\n"));
  Child d{daemon_argv(show_), {}, dir_ / "d.err"};
  std::this_thread::sleep_for(2300ms);
  ::kill(d.pid(), SIGTERM);
  ASSERT_EQ(d.wait(10s), 0) << d.err();
  std::this_thread::sleep_for(200ms);  // a device fade started last finishes on the device
  sim.stop(SIGTERM, 5s);

  const auto lines = td::read_light_log(log);
  ASSERT_GT(lines.size(), 10U) << ae::test::read_text(log);
  const auto edges = td::rising_edges(lines);
  ASSERT_GE(edges.size(), 5U) << ae::test::read_text(log);
  for (std::size_t i = 0; i + 1 < edges.size(); ++i) {
    EXPECT_EQ(edges[i + 1].second, (edges[i].second + 1) % 3) << "red, green, blue in turn, at " << edges[i + 1].first;
    EXPECT_NEAR(edges[i + 1].first - edges[i].first, kDwell / 1000.0, 0.020) << "step timing at " << edges[i].first;
    // the middle of the steady part of the step: exactly one channel, the others exactly 0
    const auto mid = td::light_at(lines, (edges[i].first + edges[i + 1].first) / 2 + 0.03);
    ASSERT_TRUE(mid);
    const double levels[3] = {mid->r, mid->g, mid->b};
    for (int c = 0; c < 3; ++c) {
      if (c == edges[i].second)
        EXPECT_EQ(levels[c], 1.0) << "at " << mid->t;
      else
        EXPECT_EQ(levels[c], 0.0) << "leak into channel " << c << " at " << mid->t;
    }
  }
  const auto& last = lines.back();
  EXPECT_EQ(last.r + last.g + last.b + last.w, 0.0) << "SIGTERM fades to off: " << ae::test::read_text(log);
}

TEST_F(DaemonE2e, TheModbusSimKilledAndRestartedMidShowIsReplayed) {
  const int port = ae::test::free_tcp_port();
  ASSERT_GT(port, 0);
  const auto log1 = dir_ / "light1.jsonl";
  const auto log2 = dir_ / "light2.jsonl";
  auto sim = std::make_unique<Child>(td::modbus_sim_argv(port, log1), std::filesystem::path{}, dir_ / "sim1.err");
  ASSERT_TRUE(ae::test::wait_for_port(port));
  td::write_file(show_, td::rgb_show(td::modbus_address(port), 400, 50));
  Child d{daemon_argv(show_), {}, dir_ / "d.err"};
  ASSERT_TRUE(td::eventually([&] { return td::rising_edges(td::read_light_log(log1)).size() >= 2; }, 5s));
  sim->kill();  // the controller loses power mid-show
  EXPECT_TRUE(td::eventually([&] { return d.err().find("<4>light modbus-tcp://") != std::string::npos; }, 3s))
      << "the lost device is logged as a warning: " << d.err();
  EXPECT_TRUE(d.running()) << d.err();
  sim = std::make_unique<Child>(td::modbus_sim_argv(port, log2), std::filesystem::path{}, dir_ / "sim2.err");
  ASSERT_TRUE(ae::test::wait_for_port(port));
  // reconnect (backoff 0.5 s doubling) and replay: the show goes on on the new controller
  EXPECT_TRUE(td::eventually([&] { return td::rising_edges(td::read_light_log(log2)).size() >= 3; }, 6s))
      << ae::test::read_text(log2) << d.err();
  EXPECT_NE(d.err().find("<6>ready"), std::string::npos);
  const auto lost = d.err().find("<4>light modbus-tcp://");
  ASSERT_NE(lost, std::string::npos);
  EXPECT_NE(d.err().find(": ok", lost), std::string::npos) << "health recovers: " << d.err();
  ::kill(d.pid(), SIGTERM);
  EXPECT_EQ(d.wait(10s), 0) << d.err();
}

TEST_F(DaemonE2e, AnUnreachableLightDoesNotHoldReadyOrShutdownBack) {
  const int port = ae::test::free_tcp_port();  // nothing listens there
  td::write_file(show_, td::rgb_show(td::modbus_address(port), 400, 50));
  Child d{daemon_argv(show_), {}, dir_ / "d.err"};
  ASSERT_TRUE(td::eventually([&] { return d.err().find("<6>ready") != std::string::npos; }, 6s)) << d.err();
  EXPECT_NE(d.err().find("0/1 lights online"), std::string::npos) << d.err();
  ::kill(d.pid(), SIGTERM);
  EXPECT_EQ(d.wait(10s), 0) << d.err();
}

TEST_F(DaemonE2e, AVisitorButtonHeldOnTheSimRevealsItsLight) {
  const int port = ae::test::free_tcp_port();
  ASSERT_GT(port, 0);
  const auto log = dir_ / "light.jsonl";
  auto argv = td::modbus_sim_argv(port, log);
  argv.insert(argv.end(), {"--press", "0"});  // discrete input 0 reads 1: a visitor holds the button
  Child sim{argv, {}, dir_ / "sim.err"};
  ASSERT_TRUE(ae::test::wait_for_port(port)) << sim.err();
  auto text = td::rgb_show(td::modbus_address(port), 400, 50);
  const std::string button = "button = \"modbus-tcp://127.0.0.1:" + std::to_string(port) +
                             "/1?discrete=0\"\nbutton_reveals = \"blue\"\nhold_ms = 5000\n";
  text.replace(text.find("program = \"rgb\"\n"), 0, button);
  td::write_file(show_, text);
  Child d{daemon_argv(show_), {}, dir_ / "d.err"};
  ASSERT_TRUE(td::eventually([&] { return d.err().find("visitor button pressed") != std::string::npos; }, 5s))
      << d.err();
  std::this_thread::sleep_for(1500ms);  // longer than a whole red-green-blue cycle
  const auto lines = td::read_light_log(log);
  ASSERT_FALSE(lines.empty());
  EXPECT_EQ(lines.back().b, 1.0) << ae::test::read_text(log);
  EXPECT_EQ(lines.back().r + lines.back().g, 0.0) << ae::test::read_text(log);
  EXPECT_EQ(d.err().find("visitor button pressed"), d.err().rfind("visitor button pressed"))
      << "a held button fires once: " << d.err();
  ::kill(d.pid(), SIGTERM);
  EXPECT_EQ(d.wait(10s), 0) << d.err();
}

TEST(DaemonUnit, TheShippedServiceFileVerifies) {
  AE_REQUIRE_PROGRAM("systemd-analyze");
  ae::test::TempDir dir;
  const auto text = ae::test::read_text(ae::test::source_path("configs/systemd/edutainerd.service"));
  ASSERT_NE(text.find("Type=notify"), std::string::npos);
  for (const char* key : {"WatchdogSec=", "ExecReload=/bin/kill -HUP $MAINPID", "NoNewPrivileges=yes",
                          "ProtectSystem=strict", "PrivateTmp=yes", "DeviceAllow=char-hidraw rw",
                          "RestrictAddressFamilies=AF_UNIX AF_INET AF_INET6 AF_NETLINK", "SupplementaryGroups="})
    EXPECT_NE(text.find(key), std::string::npos) << key;
  // verify checks that ExecStart is executable: point it at the binary we built
  const auto unit = dir / "edutainerd.service";
  td::write_file(unit, std::regex_replace(text, std::regex("/usr/local/bin/edutainerd"), daemon_exe()));
  auto r = ae::test::run_command("systemd-analyze verify " + ae::test::quote(unit.string()));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output, "") << "systemd-analyze warns about the unit";
  // and the check can fail: a misspelt key is reported
  td::write_file(unit, std::regex_replace(text, std::regex("WatchdogSec"), "WatchdgSec"));
  r = ae::test::run_command("systemd-analyze verify " + ae::test::quote(unit.string()));
  EXPECT_NE(r.output.find("WatchdgSec"), std::string::npos) << r.output;
}

}  // namespace
