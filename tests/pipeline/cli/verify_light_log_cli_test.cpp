// SPDX-License-Identifier: GPL-2.0-or-later
// `edutainer verify PRINT_DIR --light-log LOG` end to end: a real edutainer-sim Modbus dimmer,
// driven red, then green, then blue by mbpoll, records its light log; verify replays it on a small
// print compensated for that lamp and judges each steady step. Hostile logs and flags exit 2.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <chrono>
#include <csignal>
#include <fstream>
#include <thread>

#include "tests/support/net.h"
#include "tests/support/paths.h"
#include "tests/support/peers.h"
#include "tests/support/process.h"
#include "tests/support/shared_data.h"
#include "tests/support/sphere_obj.h"

namespace ae::test {
namespace {

using ::testing::HasSubstr;
using namespace std::chrono_literals;
namespace fs = std::filesystem;

std::string edutainer() { return quote((bin_dir() / "edutainer").string()); }

class VerifyLightLogCli : public ::testing::Test {
 protected:
  void SetUp() override {
    // Compensated (the default) for the Wiren Board dimmer's strip, the lamp the simulator plays.
    const auto run = make_three_sphere_print(tmp.path(), out);
    ASSERT_EQ(run.exit_code, 0) << run.output;
  }
  CommandResult verify(const std::string& flags) const {
    return run_command(edutainer() + " verify " + quote(out.string()) + " " + flags);
  }
  TempDir tmp;
  fs::path out = tmp / "out";
  fs::path log = tmp / "light.jsonl";
};

TEST_F(VerifyLightLogCli, ARealSimulatorLogOfRedGreenBlueRevealsEachStructure) {
  AE_REQUIRE_PROGRAM("mbpoll");
  const std::string sim = executable("edutainer-sim").string();
  AE_REQUIRE_PEER_IF(fs::exists(sim), "edutainer-sim (" + sim + ")");
  std::unique_ptr<Child> proc;
  int port = 0;
  for (int attempt = 0; attempt < 3 && port == 0; ++attempt) {
    const int p = free_tcp_port();
    proc = std::make_unique<Child>(
        std::vector<std::string>{sim, "modbus", "--tcp", "127.0.0.1:" + std::to_string(p), "--map", "wirenboard-mrgb",
                                 "--maps-dir", source_path("configs/devices").string(), "--set", "13=2", "--log",
                                 log.string(), "-q"},
        tmp / "sim.out", tmp / "sim.err");
    if (wait_for_port(p, 5s)) port = p;
  }
  ASSERT_NE(port, 0) << "edutainer-sim did not listen";
  // Holding registers 0, 1, 2 are G, R, B (mbpoll's references are 1-based); a 20 ms fade.
  for (const char* grb : {"0 255 0", "255 0 0", "0 0 255"}) {
    const auto w = run_command("mbpoll -m tcp -p " + std::to_string(port) + " -a 1 -r 1 -t 4 -1 127.0.0.1 " + grb);
    ASSERT_EQ(w.exit_code, 0) << w.output;
    std::this_thread::sleep_for(450ms);
  }
  const auto rc = proc->stop(SIGTERM, 5s);
  ASSERT_TRUE(rc.has_value());
  ASSERT_EQ(*rc, 0) << proc->err();

  const auto run = verify("--light-log " + quote(log.string()) + " --lamp wirenboard-mrgb --min-step-ms 300");
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_THAT(run.output, HasSubstr("measured model, lamp wirenboard-mrgb (from --lamp)"));
  EXPECT_THAT(run.output, ::testing::ContainsRegex("red +reveals bones +IoU"));
  EXPECT_THAT(run.output, ::testing::ContainsRegex("green +reveals skin +IoU"));
  EXPECT_THAT(run.output, ::testing::ContainsRegex("blue +reveals vessels +IoU"));
  EXPECT_THAT(run.output, HasSubstr("passes under"));

  // The same log judged as if it had leaked: a green level during the red step fails it by name.
  std::ifstream in(log);
  std::string text, line;
  bool leaked = false;
  while (std::getline(in, line)) {
    if (!leaked && line.find("\"r\": 1.000000, \"g\": 0.000000") != std::string::npos) {
      line.replace(line.find("\"g\": 0.000000"), 13, "\"g\": 0.020000");
      leaked = true;
    }
    text += line + "\n";
  }
  ASSERT_TRUE(leaked) << text;
  std::ofstream(tmp / "leaky.jsonl") << text;
  const auto leaky =
      verify("--light-log " + quote((tmp / "leaky.jsonl").string()) + " --lamp wirenboard-mrgb --min-step-ms 300");
  EXPECT_EQ(leaky.exit_code, 3) << leaky.output;
  EXPECT_THAT(leaky.output, ::testing::ContainsRegex("failed: step [0-9] \\([0-9.-]+ s, red\\): the other channels "
                                                     "are not exactly 0"));
}

// The log is read before the print (no print needed to be refused), every flag before either.
TEST(VerifyLightLogFlags, HostileLogsAndFlagsAreInputErrors) {
  TempDir tmp;
  const fs::path out = tmp / "out";
  fs::create_directories(out);
  const auto verify = [&](const std::string& flags) {
    return run_command(edutainer() + " verify " + quote(out.string()) + " " + flags);
  };
  std::ofstream(tmp / "garbage.jsonl") << "{\"t\": 0, \"r\": 0, \"g\": 0, \"b\": 0}\nnot json at all\n";
  std::ofstream(tmp / "empty.jsonl");
  ASSERT_EQ(::mkfifo((tmp / "fifo.jsonl").c_str(), 0600), 0);
  fs::create_directories(tmp / "folder.jsonl");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--light-log " + quote((tmp / "garbage.jsonl").string()), "garbage.jsonl:2: not valid JSON"},
      {"--light-log " + quote((tmp / "empty.jsonl").string()), "the light log is empty"},
      {"--light-log " + quote((tmp / "fifo.jsonl").string()), "a FIFO"},
      {"--light-log " + quote((tmp / "folder.jsonl").string()), "a folder"},
      {"--light-log " + quote((tmp / "missing.jsonl").string()), "missing.jsonl"},
      {"--lamp wirenboard-mrgb", "need --light-log"},
      {"--light-log " + quote((tmp / "garbage.jsonl").string()) + " --schedule-check 4000,abc",
       "--schedule-check entry 2 \"abc\""},
      {"--light-log x --step-tolerance nan", "--step-tolerance"},
      {"--light-log x --min-step-ms -5", "--min-step-ms"},
  };
  std::ofstream(tmp / "good.jsonl")
      << "{\"t\": 0, \"r\": 1, \"g\": 0, \"b\": 0}\n{\"t\": 5, \"r\": 1, \"g\": 0, \"b\": 0}\n";
  const auto no_print = verify("--light-log " + quote((tmp / "good.jsonl").string()));
  EXPECT_EQ(no_print.exit_code, 2) << no_print.output;
  EXPECT_THAT(no_print.output, HasSubstr("not a print folder"));
  for (const auto& [flags, says] : cases) {
    const auto run = verify(flags);
    EXPECT_EQ(run.exit_code, 2) << flags << "\n" << run.output;
    EXPECT_THAT(run.output, HasSubstr(says)) << flags;
  }
}

}  // namespace
}  // namespace ae::test
