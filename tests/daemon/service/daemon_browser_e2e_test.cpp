// SPDX-License-Identifier: GPL-2.0-or-later
// The whole chain a member of staff uses: headless chromium clicks the staff page served by the
// real edutainerd, whose stations' lights are `edutainer-sim modbus` units over TCP; the light
// logs of the emulated devices say what the visitors saw. knee's program never shows blue, so
// blue on its device can only come from the click; skull holds red and must stay red.
// Needs chromium, chromium-driver and python3-selenium: skipped without them, FAILS under CI=true.
#include <gtest/gtest.h>

#include <algorithm>
#include <csignal>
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

/// knee cycles red and green (short steps, never blue); skull holds red; the API on `api_port`.
std::string two_station_show(int api_port, int knee_port, int skull_port) {
  return "hold_ms = 60000\n\n[api]\nlisten = \"127.0.0.1:" + std::to_string(api_port) +
         "\"\n\n"
         "[[station]]\nname = \"knee\"\nlights = [ { address = \"" +
         td::modbus_address(knee_port) +
         "\" } ]\nprogram = \"red_green\"\n\n"
         "[[station]]\nname = \"skull\"\nlights = [ { address = \"" +
         td::modbus_address(skull_port) +
         "\" } ]\nprogram = \"red\"\n\n"
         "[program.red_green]\nsteps = [\n  { light = \"red\", dwell_ms = 500, fade_ms = 50 },\n"
         "  { light = \"green\", dwell_ms = 500, fade_ms = 50 },\n]\n\n"
         "[program.red]\nsteps = [ { light = \"red\", dwell_ms = 500 } ]\n";
}

bool is_blue(const td::LogLine& l) { return l.b > 0.0 && l.r == 0.0 && l.g == 0.0; }
bool is_red(const td::LogLine& l) { return l.r > 0.0 && l.g == 0.0 && l.b == 0.0; }

TEST(DaemonBrowserE2e, AClickOnTheStaffPageTurnsTheEmulatedDeviceBlueAndLeavesTheOtherStation) {
  AE_REQUIRE_BROWSER();
  ::unsetenv("NOTIFY_SOCKET");
  ae::test::TempDir dir;
  const int knee_port = ae::test::free_tcp_port(), skull_port = ae::test::free_tcp_port();
  const int api_port = ae::test::free_tcp_port();
  ASSERT_GT(knee_port, 0);
  ASSERT_GT(skull_port, 0);
  ASSERT_GT(api_port, 0);
  ASSERT_NE(knee_port, skull_port);
  const auto knee_log = dir / "knee.jsonl", skull_log = dir / "skull.jsonl";
  Child knee_sim{td::modbus_sim_argv(knee_port, knee_log), {}, dir / "knee_sim.err"};
  Child skull_sim{td::modbus_sim_argv(skull_port, skull_log), {}, dir / "skull_sim.err"};
  ASSERT_TRUE(ae::test::wait_for_port(knee_port)) << knee_sim.err();
  ASSERT_TRUE(ae::test::wait_for_port(skull_port)) << skull_sim.err();

  const auto show = dir / "show.toml";
  td::write_file(show, two_station_show(api_port, knee_port, skull_port));
  Child d{{ae::test::executable("edutainerd").string(), "--config", show.string(), "--devices-dir",
           ae::test::source_path("configs/devices").string()},
          {},
          dir / "d.err"};
  ASSERT_TRUE(ae::test::wait_for_port(api_port)) << d.err();
  // the show runs on both devices before the click: knee has been red and green, never blue
  ASSERT_TRUE(td::eventually([&] { return td::rising_edges(td::read_light_log(knee_log)).size() >= 2; }, 5s))
      << ae::test::read_text(knee_log) << d.err();
  for (const auto& l : td::read_light_log(knee_log)) ASSERT_EQ(l.b, 0.0) << "knee's program shows no blue, t=" << l.t;
  const auto skull_before = td::read_light_log(skull_log);
  ASSERT_FALSE(skull_before.empty()) << d.err();
  ASSERT_TRUE(is_red(skull_before.back())) << ae::test::read_text(skull_log);

  const auto script = ae::test::source_path("tests/daemon/api/staff_page_browser.py");
  const auto r =
      ae::test::run({ae::test::kSystemPython, script.string(), "http://127.0.0.1:" + std::to_string(api_port) + "/",
                     (dir / "profile").string(), "--click", "knee", "blue"},
                    dir.path(), "browser", 90s);
  ASSERT_TRUE(r.code.has_value()) << "the browser did not finish in 90 s\n" << r.err;
  ASSERT_EQ(*r.code, 0) << r.out << r.err;

  // on the emulated device: blue alone after the override fade, and still blue past a whole cycle
  EXPECT_TRUE(td::eventually(
      [&] {
        const auto lines = td::read_light_log(knee_log);
        return !lines.empty() && is_blue(lines.back());
      },
      3s))
      << ae::test::read_text(knee_log);
  std::this_thread::sleep_for(1200ms);
  const auto knee = td::read_light_log(knee_log);
  ASSERT_FALSE(knee.empty());
  EXPECT_TRUE(is_blue(knee.back())) << "the reveal holds: " << ae::test::read_text(knee_log);

  // skull never left red: from its first red line on (the unit starts dark) nothing else
  const auto skull = td::read_light_log(skull_log);
  ASSERT_GE(skull.size(), skull_before.size());
  const auto first_red = std::find_if(skull.begin(), skull.end(), is_red);
  ASSERT_NE(first_red, skull.end());
  const auto changed = std::find_if(first_red, skull.end(), [](const td::LogLine& l) { return !is_red(l); });
  EXPECT_TRUE(changed == skull.end()) << "skull changed at t=" << (changed == skull.end() ? 0.0 : changed->t) << ": "
                                      << ae::test::read_text(skull_log);

  ::kill(d.pid(), SIGTERM);
  EXPECT_EQ(d.wait(10s), 0) << d.err();
}

}  // namespace
