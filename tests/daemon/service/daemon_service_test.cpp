// SPDX-License-Identifier: GPL-2.0-or-later
// The service's parts one by one: log lines, notify messages against a fake NOTIFY_SOCKET, the
// frame grid, signals as a file descriptor, the state JSON, and a Service in process on sim:
// lights (Control operations, reload keeps the show, stop reaches the safe state).
#include <gtest/gtest.h>
#include <poll.h>

#include <csignal>
#include <cstdlib>
#include <optional>
#include <thread>

#include "controller/devices/system_links.h"
#include "daemon/service/button_poller.h"
#include "daemon/service/frame_timer.h"
#include "daemon/service/log.h"
#include "daemon/service/notify.h"
#include "daemon/service/service.h"
#include "daemon/service/signals.h"
#include "daemon/service/state_json.h"
#include "tests/daemon/service/daemon_test_support.h"
#include "tests/support/paths.h"
#include "tests/support/shared_data.h"

namespace ae::daemon {
namespace {

using namespace std::chrono_literals;
namespace td = ae::test::daemon;

TEST(DaemonLog, LinesCarryTheJournaldPriorityAndStayOneLine) {
  EXPECT_EQ(log_line(Priority::err, "boom"), "<3>boom\n");
  EXPECT_EQ(log_line(Priority::warning, "w"), "<4>w\n");
  EXPECT_EQ(log_line(Priority::info, "a\nb\rc"), "<6>a b c\n");
  EXPECT_EQ(log_line(Priority::info, ""), "<6>\n");
}

TEST(DaemonNotify, MessagesAreSystemdsOwn) {
  EXPECT_EQ(ready_message(""), "READY=1");
  EXPECT_EQ(ready_message("1/1 lights online"), "READY=1\nSTATUS=1/1 lights online");
  EXPECT_EQ(reloading_message(std::chrono::microseconds(1234567), ""), "RELOADING=1\nMONOTONIC_USEC=1234567");
  EXPECT_EQ(reloading_message(std::chrono::nanoseconds(999), "r"), "RELOADING=1\nMONOTONIC_USEC=0\nSTATUS=r");
}

TEST(DaemonNotify, WatchdogPingsAtHalfTheTimeoutNeverBelowAMillisecond) {
  EXPECT_FALSE(watchdog_ping_interval(0));
  EXPECT_EQ(*watchdog_ping_interval(10'000'000), std::chrono::microseconds(5'000'000));
  EXPECT_EQ(*watchdog_ping_interval(1), std::chrono::microseconds(1000));
  EXPECT_EQ(*watchdog_ping_interval(UINT64_MAX), std::chrono::microseconds(UINT64_MAX / 2));
}

class EnvGuard {
 public:
  EnvGuard(const char* name, const std::string& value) : name_{name} { ::setenv(name, value.c_str(), 1); }
  ~EnvGuard() { ::unsetenv(name_); }
  EnvGuard(const EnvGuard&) = delete;
  EnvGuard& operator=(const EnvGuard&) = delete;

 private:
  const char* name_;
};

TEST(DaemonNotify, WithoutNotifySocketNothingIsSentAndNothingFails) {
  ::unsetenv("NOTIFY_SOCKET");
  ::unsetenv("WATCHDOG_USEC");
  Notifier n;
  EXPECT_FALSE(n.enabled());
  EXPECT_FALSE(n.watchdog_interval());
  n.ready("x");
  n.watchdog();
  n.stopping();
}

#if AE_HAVE_SYSTEMD
TEST(DaemonNotify, AFakeNotifySocketReceivesReadyReloadingWatchdogStopping) {
  ae::test::TempDir dir;
  td::NotifySocket socket{dir / "notify.sock"};
  ASSERT_TRUE(socket.bound());
  EnvGuard env{"NOTIFY_SOCKET", socket.path().string()};
  EnvGuard usec{"WATCHDOG_USEC", "200000"};
  EnvGuard pid{"WATCHDOG_PID", std::to_string(::getpid())};
  Notifier n;
  ASSERT_TRUE(n.enabled());
  ASSERT_TRUE(n.watchdog_interval());
  EXPECT_EQ(*n.watchdog_interval(), std::chrono::microseconds(100000));
  n.ready("2/3 lights online");
  EXPECT_EQ(socket.wait_for("READY=1", 2s).value_or(""), "READY=1\nSTATUS=2/3 lights online");
  n.reloading(std::chrono::seconds(5), "");
  EXPECT_EQ(socket.wait_for("RELOADING=1", 2s).value_or(""), "RELOADING=1\nMONOTONIC_USEC=5000000");
  n.watchdog();
  EXPECT_EQ(socket.wait_for("WATCHDOG", 2s).value_or(""), "WATCHDOG=1");
  n.stopping();
  EXPECT_EQ(socket.wait_for("STOPPING", 2s).value_or(""), "STOPPING=1");
}

TEST(DaemonNotify, AWatchdogMeantForAnotherProcessIsNotOurs) {
  EnvGuard usec{"WATCHDOG_USEC", "200000"};
  EnvGuard pid{"WATCHDOG_PID", std::to_string(::getpid() + 1)};
  EXPECT_FALSE(Notifier{}.watchdog_interval());
}

TEST(DaemonNotify, AHostileWatchdogValueMeansNoWatchdog) {
  for (const char* bad : {"", "abc", "-5", "0", "1e9", "99999999999999999999999"}) {
    EnvGuard usec{"WATCHDOG_USEC", bad};
    EXPECT_FALSE(Notifier{}.watchdog_interval()) << bad;
  }
}
#endif

TEST(DaemonFrames, DeadlinesSitOnOneGridAndLateFramesSkip) {
  const ClockTime start{1'000'000};
  const ClockTime period = 20ms;
  EXPECT_EQ(next_frame(start, period, start), start + period);
  EXPECT_EQ(next_frame(start, period, start + 1ns), start + period);
  EXPECT_EQ(next_frame(start, period, start + period), start + 2 * period);
  EXPECT_EQ(next_frame(start, period, start + period - 1ns), start + period);
  // 3.5 frames late: the next slot on the grid, not four frames in a burst
  EXPECT_EQ(next_frame(start, period, start + 3 * period + 10ms), start + 4 * period);
  EXPECT_EQ(next_frame(start, period, ClockTime{0}), start + period);
  // a long run keeps the grid: no drift after a million frames
  EXPECT_EQ(next_frame(start, period, start + 1'000'000 * period + 1ns), start + 1'000'001 * period);
}

TEST(DaemonFrames, TheTimerFiresForADeadlineInThePast) {
  auto timer = FrameTimer::open();
  ASSERT_TRUE(timer) << timer.error().message();
  const MonotonicClock clock;
  ASSERT_TRUE(timer->arm(clock.now() - 1s));
  pollfd p{timer->fd(), POLLIN, 0};
  ASSERT_EQ(::poll(&p, 1, 2000), 1);
  timer->acknowledge();
  ASSERT_TRUE(timer->arm(ClockTime{0}));  // at boot: fires, never disarms
  ASSERT_EQ(::poll(&p, 1, 2000), 1);
  timer->acknowledge();
  ASSERT_TRUE(timer->arm(clock.now() + 1h));
  EXPECT_EQ(::poll(&p, 1, 0), 0);
}

TEST(DaemonSignals, ABurstOfHangupsReadsAsAFewAndTerminateIsSeen) {
  auto signals = SignalFd::open();
  ASSERT_TRUE(signals) << signals.error().message();
  for (int i = 0; i < 100; ++i) ASSERT_EQ(::raise(SIGHUP), 0);
  auto got = signals->drain();
  ASSERT_GE(got.size(), 1U);
  EXPECT_LE(got.size(), 100U);
  for (const auto s : got) EXPECT_EQ(s, Signal::hangup);
  EXPECT_TRUE(signals->drain().empty());
  ASSERT_EQ(::raise(SIGTERM), 0);
  ASSERT_EQ(::raise(SIGINT), 0);
  got = signals->drain();
  ASSERT_FALSE(got.empty());
  for (const auto s : got) EXPECT_EQ(s, Signal::terminate);
}

TEST(DaemonButtons, APressIsTheRisingEdgeOnly) {
  EXPECT_TRUE(pressed_edge(false, true));
  EXPECT_FALSE(pressed_edge(true, true));
  EXPECT_FALSE(pressed_edge(true, false));
  EXPECT_FALSE(pressed_edge(false, false));
}

TEST(DaemonState, TheJsonHasTheContractsFields) {
  DaemonState s;
  s.show_file = "/etc/edutainer/show.toml";
  s.uptime_s = 12.5;
  s.reload = {false, "show.toml:7: bad", 3.0};
  s.frames = {50, 1234, 2, 7.5};
  show::StationView v;
  v.name = "knee";
  v.program = "rgb";
  v.step = 0;
  v.steps = 3;
  v.light = "red";
  v.rgb = {255, 0, 0};
  v.reveals = "bones";
  v.source = show::Source::operator_;
  v.hold_left_s = 2.5;
  s.stations = {v};
  s.lux_hours_per_year = {12345.0};
  DeviceState d;
  d.address = "sim:knee";
  d.role = show::Role::internal;
  d.health.state = controller::HealthState::degraded;
  d.health.last_error = "refused";
  d.stats.written = 120;
  d.stats.errors = 2;
  s.devices = {{d}};
  const auto j = state_json(s);
  EXPECT_EQ(j["show"], "/etc/edutainer/show.toml");
  EXPECT_EQ(j["uptime_s"], 12.5);
  EXPECT_EQ(j["blackout"], false);
  EXPECT_EQ(j["reload"]["ok"], false);
  EXPECT_EQ(j["reload"]["message"], "show.toml:7: bad");
  EXPECT_EQ(j["reload"]["at_s"], 3.0);
  EXPECT_EQ(j["frames"]["hz"], 50);
  EXPECT_EQ(j["frames"]["count"], 1234);
  EXPECT_EQ(j["frames"]["missed"], 2);
  EXPECT_EQ(j["frames"]["late_max_ms"], 7.5);
  const auto& st = j["stations"][0];
  EXPECT_EQ(st["name"], "knee");
  EXPECT_EQ(st["program"], "rgb");
  EXPECT_EQ(st["step"], 0);
  EXPECT_EQ(st["steps"], 3);
  EXPECT_EQ(st["light"], "red");
  EXPECT_EQ(st["rgb"], nlohmann::json::array({255, 0, 0}));
  EXPECT_EQ(st["reveals"], "bones");
  EXPECT_EQ(st["source"], "operator");
  EXPECT_EQ(st["open"], true);
  EXPECT_EQ(st["hold_left_s"], 2.5);
  EXPECT_EQ(st["lux_hours_per_year"], 12345.0);
  const auto& dev = st["devices"][0];
  EXPECT_EQ(dev["address"], "sim:knee");
  EXPECT_EQ(dev["role"], "internal");
  EXPECT_EQ(dev["health"], "degraded");
  EXPECT_EQ(dev["last_error"], "refused");
  EXPECT_EQ(dev["writes"], 120);
  EXPECT_EQ(dev["errors"], 2);
  s.stations[0].hold_left_s.reset();
  EXPECT_TRUE(state_json(s)["stations"][0]["hold_left_s"].is_null());
  EXPECT_EQ(state_json(DaemonState{})["stations"], nlohmann::json::array());
}

// ---- a Service in process, on sim: lights ----

class DaemonServiceTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ::unsetenv("NOTIFY_SOCKET");
    td::write_file(file_, td::rgb_show("sim:knee", 400, 40));
  }
  [[nodiscard]] Result<std::unique_ptr<Service>> make() {
    ServiceOptions o;
    o.config = file_;
    o.devices_dir = ae::test::source_path("configs/devices");
    o.ready_timeout = 2s;
    o.stop_timeout = 2s;
    return Service::create(o, links_);
  }

  ae::test::TempDir dir_;
  std::filesystem::path file_ = dir_ / "show.toml";
  controller::SystemLinks links_;
};

TEST_F(DaemonServiceTest, StateNamesTheShowStationAndHealthyDevice) {
  auto service = make();
  ASSERT_TRUE(service) << service.error().message();
  Service& s = **service;
  std::thread loop([&] { EXPECT_EQ(s.run(nullptr), 0); });
  EXPECT_TRUE(td::eventually([&] { return s.ready(); }, 3s));
  const auto j = s.state();
  EXPECT_EQ(j["show"], file_.string());
  EXPECT_GE(j["uptime_s"].get<double>(), 0.0);
  ASSERT_EQ(j["stations"].size(), 1U);
  EXPECT_EQ(j["stations"][0]["name"], "knee");
  EXPECT_EQ(j["stations"][0]["steps"], 3);
  EXPECT_EQ(j["stations"][0]["devices"][0]["address"], "sim:knee");
  EXPECT_EQ(j["stations"][0]["devices"][0]["health"], "ok");
  EXPECT_GE(j["stations"][0]["devices"][0]["writes"].get<int>(), 1);
  s.request_stop();
  loop.join();
}

TEST_F(DaemonServiceTest, ControlOperationsAnswerWithTheRightKinds) {
  auto service = make();
  ASSERT_TRUE(service) << service.error().message();
  Service& s = **service;
  std::thread loop([&] { EXPECT_EQ(s.run(nullptr), 0); });
  show::RevealRequest blue;
  blue.light = "blue";
  blue.hold = 5s;
  auto st = s.reveal("nope", blue);
  ASSERT_FALSE(st);
  EXPECT_EQ(st.error().kind(), ErrorKind::not_found);
  show::RevealRequest bad;
  bad.light = "ultraviolet";
  st = s.reveal("knee", bad);
  ASSERT_FALSE(st);
  EXPECT_EQ(st.error().kind(), ErrorKind::invalid_input);
  ASSERT_TRUE(s.reveal("knee", blue));
  auto j = s.state();
  EXPECT_EQ(j["stations"][0]["light"], "blue");
  EXPECT_EQ(j["stations"][0]["source"], "operator");
  ASSERT_TRUE(s.cycle("knee"));
  EXPECT_EQ(s.state()["stations"][0]["source"], "show");
  EXPECT_FALSE(s.cycle("nope"));
  ASSERT_TRUE(s.blackout());
  j = s.state();
  EXPECT_EQ(j["blackout"], true);
  EXPECT_EQ(j["stations"][0]["light"], "off");
  s.request_stop();
  loop.join();
  EXPECT_FALSE(s.reveal("knee", blue)) << "commands after the stop are refused";
}

TEST_F(DaemonServiceTest, ABrokenReloadKeepsTheRunningShowAndSaysWhereItIsWrong) {
  auto service = make();
  ASSERT_TRUE(service) << service.error().message();
  Service& s = **service;
  td::write_file(file_, td::broken_show());
  const auto st = s.reload();
  ASSERT_FALSE(st);
  EXPECT_NE(st.error().message().find("show.toml:7"), std::string::npos) << st.error().message();
  auto j = s.state();
  EXPECT_EQ(j["reload"]["ok"], false);
  EXPECT_NE(j["reload"]["message"].get<std::string>().find("show.toml:7"), std::string::npos);
  EXPECT_EQ(j["stations"][0]["program"], "rgb");
  EXPECT_EQ(j["stations"][0]["steps"], 3);
  // a light the registry cannot build is refused at reload too, naming it
  td::write_file(file_, td::rgb_show("modbus-tcp://127.0.0.1:1/1?map=no-such-map", 400, 40));
  const auto missing = s.reload();
  ASSERT_FALSE(missing);
  EXPECT_NE(missing.error().message().find("no-such-map"), std::string::npos) << missing.error().message();
  // a good file again: reloaded, same light
  td::write_file(file_, td::rgb_show("sim:knee", 500, 40));
  ASSERT_TRUE(s.reload());
  j = s.state();
  EXPECT_EQ(j["reload"]["ok"], true);
  EXPECT_EQ(j["reload"]["message"], "");
}

// The reload asks the listener to move only when [api] changes, and a refusal fails the whole
// reload: the running show stays, the state says why.
TEST_F(DaemonServiceTest, AReloadMovesTheApiThroughItsListenerOnlyWhenApiChanges) {
  struct FakeListener final : ApiListener {
    std::vector<show::ApiConfig> asked;
    std::optional<std::string> refuse;
    Result<std::string> rebind(const show::ApiConfig& c) override {
      asked.push_back(c);
      if (refuse) return fail(ErrorKind::io, c.listen_at + ": " + *refuse);
      return c.listen;
    }
  } listener;
  auto service = make();
  ASSERT_TRUE(service) << service.error().message();
  Service& s = **service;
  s.set_api_listener(&listener);
  td::write_file(file_, td::rgb_show("sim:knee", 500, 40));  // same [api]: not moved
  ASSERT_TRUE(s.reload());
  EXPECT_TRUE(listener.asked.empty());

  const auto moved_show = [](int dwell) {
    auto text = td::rgb_show("sim:knee", dwell, 40);
    return text.replace(text.find("127.0.0.1:0"), 11, "127.0.0.1:8471");
  };
  listener.refuse = "the API cannot listen on 127.0.0.1:8471: Address already in use";
  td::write_file(file_, moved_show(600));
  const auto refused = s.reload();
  ASSERT_FALSE(refused);
  ASSERT_EQ(listener.asked.size(), 1U);
  EXPECT_EQ(listener.asked[0].listen, "127.0.0.1:8471");
  EXPECT_EQ(listener.asked[0].listen_at, file_.string() + ":2:10: api.listen");
  EXPECT_NE(refused.error().message().find("show.toml:2:10: api.listen: the API cannot listen"), std::string::npos)
      << refused.error().message();
  EXPECT_NE(refused.error().message().find("the API stays on 127.0.0.1:0"), std::string::npos);
  auto j = s.state();
  EXPECT_EQ(j["reload"]["ok"], false);
  EXPECT_NE(j["reload"]["message"].get<std::string>().find("api.listen"), std::string::npos);
  EXPECT_EQ(s.api_config().listen, "127.0.0.1:0") << "the running show (and its [api]) kept";

  listener.refuse.reset();
  ASSERT_TRUE(s.reload());
  EXPECT_EQ(listener.asked.size(), 2U);
  EXPECT_EQ(s.api_config().listen, "127.0.0.1:8471");
  EXPECT_EQ(s.state()["reload"]["ok"], true);
  s.set_api_listener(nullptr);
}

TEST_F(DaemonServiceTest, CreateRefusesBrokenShowsAndDevicesFolders) {
  td::write_file(file_, td::broken_show());
  auto s = make();
  ASSERT_FALSE(s);
  EXPECT_NE(s.error().message().find("show.toml:7"), std::string::npos) << s.error().message();

  ServiceOptions o;
  o.config = file_;
  o.devices_dir = dir_ / "no-such-folder";
  td::write_file(file_, td::rgb_show("sim:knee", 400, 40));
  EXPECT_FALSE(Service::create(o, links_));
  o.devices_dir = ae::test::source_path("configs/devices");
  o.config = dir_.path();  // a folder as the show
  EXPECT_FALSE(Service::create(o, links_));
  o.config = dir_ / "missing.toml";
  EXPECT_FALSE(Service::create(o, links_));
}

TEST_F(DaemonServiceTest, CheckShowBuildsEveryDriverWithoutOpeningOne) {
  auto catalogue = controller::load_catalogue(ae::test::source_path("configs/devices"));
  ASSERT_TRUE(catalogue);
  SteadyClock clock;
  const LightPool pool{links_, *catalogue, ae::test::source_path("configs/devices"), clock};
  // a port nothing listens on: check never connects, so it passes
  td::write_file(file_, td::rgb_show(td::modbus_address(1), 400, 40));
  EXPECT_TRUE(check_show(file_, pool));
  for (const char* bad :
       {"nonsense", "modbus-tcp://127.0.0.1:1502/1?map=../../etc/passwd", "udmx/0", "nosuchfamily:123", "sim:"}) {
    td::write_file(file_, td::rgb_show(bad, 400, 40));
    auto r = check_show(file_, pool);
    EXPECT_FALSE(r) << bad;
  }
}

}  // namespace
}  // namespace ae::daemon
