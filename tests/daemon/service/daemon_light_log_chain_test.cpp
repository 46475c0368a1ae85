// SPDX-License-Identifier: GPL-2.0-or-later
// The whole chain of issue 8 §5: a print made by `edutainer print2d` for the Wiren Board dimmer,
// the real edutainerd playing a red, green, blue show (its start scene and one cycle) on `edutainer-sim modbus` (the
// simulator's light log is the record of what the lamp really did), and `edutainer verify --light-log` replaying that
// record on the print: each step reveals its structure and lasts what the show says; a wrong schedule fails, naming the
// step.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <csignal>
#include <thread>

#include "tests/daemon/service/daemon_test_support.h"
#include "tests/support/net.h"
#include "tests/support/paths.h"
#include "tests/support/process.h"
#include "tests/support/shared_data.h"
#include "tests/support/sphere_obj.h"

namespace {

using namespace std::chrono_literals;
using ::testing::ContainsRegex;
using ::testing::HasSubstr;
using ::testing::Not;
namespace td = ae::test::daemon;
namespace fs = std::filesystem;
using ae::test::Child;
using ae::test::quote;

constexpr int kDwellMs = 700;
constexpr int kFadeMs = 100;

// The steady time steady_steps() gives a step (docs/light-log.md, "Steps") runs from its first
// line at the colour (the end of the crossfade into it) to the first line after its last (the
// start of the next crossfade): its dwell less its fade. The show's first step is its start scene,
// shown unfaded as soon as the daemon reaches the device, so its length depends on how long the
// connection took: it is not checked (`*`). One whole cycle follows it: green, blue, red again.
const std::string kCycle = std::to_string(kDwellMs - kFadeMs);
const std::string kSchedule = "*," + kCycle + "," + kCycle + "," + kCycle;

ae::test::CommandResult verify(const fs::path& print, const fs::path& log, const std::string& schedule) {
  return ae::test::run_command(quote(ae::test::executable("edutainer").string()) + " verify " + quote(print.string()) +
                               " --light-log " + quote(log.string()) + " --lamp wirenboard-mrgb --schedule-check " +
                               schedule);
}

TEST(DaemonLightLogChain, WhatTheDaemonDidReplayedOnThePrintRevealsEachStepOnTime) {
  ::unsetenv("NOTIFY_SOCKET");
  ::unsetenv("WATCHDOG_USEC");
  const std::string daemon = ae::test::executable("edutainerd").string();
  ASSERT_TRUE(fs::exists(daemon)) << daemon;
  ae::test::TempDir dir;
  const fs::path print = dir / "print";
  const auto made = ae::test::make_three_sphere_print(dir.path(), print);
  ASSERT_EQ(made.exit_code, 0) << made.output;

  const int port = ae::test::free_tcp_port();
  ASSERT_GT(port, 0);
  const fs::path log = dir / "light.jsonl";
  auto sim_argv = td::modbus_sim_argv(port, log);
  sim_argv.insert(sim_argv.end(), {"--log-interval-ms", "10"});  // a fade's end known to 10 ms
  Child sim{sim_argv, {}, dir / "sim.err"};
  ASSERT_TRUE(ae::test::wait_for_port(port)) << sim.err();
  // The station names its print, so its steps say what they reveal; a short safe fade keeps the
  // dark tail after SIGTERM shorter than a step.
  auto show = td::rgb_show(td::modbus_address(port), kDwellMs, kFadeMs, "safe_fade_ms = 100\n\n");
  show.replace(show.find("program = \"rgb\"\n"), 0, "print = \"print\"\n");
  const int api_port = ae::test::free_tcp_port();
  ASSERT_GT(api_port, 0);
  show.replace(show.find("127.0.0.1:0"), 11, "127.0.0.1:" + std::to_string(api_port));
  const fs::path show_file = dir / "show.toml";
  td::write_file(show_file, show);
  Child d{{daemon, "--config", show_file.string(), "--devices-dir", ae::test::source_path("configs/devices").string()},
          {},
          dir / "d.err"};

  // The start scene and one cycle: red, green, blue, red; stop once the second green has begun to
  // fade in, so the last red's end is the show's and not the stop's (the started green is shorter
  // than a step and is not judged).
  ASSERT_TRUE(td::eventually([&] { return td::rising_edges(td::read_light_log(log)).size() >= 5; }, 10s))
      << ae::test::read_text(log) << d.err();
#if AE_HAVE_HTTP
  // The daemon knows from the print what its step reveals: green fading in shows the skin.
  const auto status = ae::test::run_command(quote(ae::test::executable("edutainerctl").string()) +
                                            " status --api http://127.0.0.1:" + std::to_string(api_port));
  EXPECT_EQ(status.exit_code, 0) << status.output << d.err();
  EXPECT_THAT(status.output, ContainsRegex("knee +green +skin +show +ok")) << status.output;
#else
  std::this_thread::sleep_for(50ms);
#endif
  ::kill(d.pid(), SIGTERM);
  ASSERT_EQ(d.wait(10s), 0) << d.err();
  std::this_thread::sleep_for(150ms);  // the safe fade started last finishes on the device
  ASSERT_TRUE(sim.stop(SIGTERM, 5s).has_value()) << sim.err();
  const auto edges = td::rising_edges(td::read_light_log(log));
  ASSERT_GE(edges.size(), 5U) << ae::test::read_text(log);
  EXPECT_EQ(edges[0].second, 0) << "the show starts red: " << ae::test::read_text(log);

  const auto run = verify(print, log, kSchedule);
  EXPECT_EQ(run.exit_code, 0) << run.output << "\n" << ae::test::read_text(log);
  EXPECT_THAT(run.output, HasSubstr("measured model, lamp wirenboard-mrgb (from --lamp)"));
  // one line per step, in the show's order, each revealing its structure
  EXPECT_THAT(run.output, ContainsRegex("step 1 [^\n]* red +reveals bones +IoU (1\\.000|0\\.9[0-9]{2})[^\n]*ok\n"
                                        " *step 2 [^\n]* green +reveals skin +IoU (1\\.000|0\\.9[0-9]{2})[^\n]*ok\n"
                                        " *step 3 [^\n]* blue +reveals vessels +IoU (1\\.000|0\\.9[0-9]{2})[^\n]*ok\n"
                                        " *step 4 [^\n]* red +reveals bones +IoU (1\\.000|0\\.9[0-9]{2})[^\n]*ok\n"))
      << run.output;
  EXPECT_THAT(run.output, Not(HasSubstr("step 5"))) << run.output;
  EXPECT_THAT(run.output, HasSubstr("passes under"));

  // The same record against a schedule the show does not have: the green step is named.
  const std::string wrong = "*," + std::to_string(kDwellMs + 200) + "," + kCycle + "," + kCycle;
  const auto late = verify(print, log, wrong);
  EXPECT_EQ(late.exit_code, 3) << late.output;
  EXPECT_THAT(late.output, ContainsRegex("failed: step 2 \\([0-9.]+-[0-9.]+ s, green\\): it lasted [0-9.]+ s, the "
                                         "schedule says 0\\.900 s"))
      << late.output;
  EXPECT_THAT(late.output, Not(HasSubstr("failed: step 1"))) << late.output;
  EXPECT_THAT(late.output, Not(HasSubstr("failed: step 3"))) << late.output;
  EXPECT_THAT(late.output, Not(HasSubstr("failed: step 4"))) << late.output;
}

}  // namespace
