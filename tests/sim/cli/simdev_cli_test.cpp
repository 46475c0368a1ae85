// SPDX-License-Identifier: GPL-2.0-or-later
// edutainer-sim as a process, driven by third-party Modbus masters: Debian's mbpoll over TCP and
// over RTU on a socat pty pair, and python3-pymodbus as a TCP client. The JSON-lines log shows
// what the light did. Tests skip cleanly when a peer is not installed (fail under CI=true); every process is bounded
// by a timeout and reaped.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "tests/support/net.h"
#include "tests/support/peers.h"
#include "tests/support/process.h"
#include "tests/support/shared_data.h"

namespace ae::test {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;

// Written by hand from devices.md §6.1 in the firmware parser's format (configs/devices/*.toml).
constexpr const char* kWirenBoardMap = R"(name = "test WB-MRGBW"
driver = "modbus_rgb"
unit = 1
scale = 255
write = "fc16"
channels = { g = 0, r = 1, b = 2, w = 3 }
fade = { register = 13, unit_ms = 10, min = 2, max = 500 }
signature = { input_register = 200, text = "WBMRGB", chars_per_register = 1 }
)";
constexpr const char* kLedscMap = R"(name = "test LEDSC"
driver = "modbus_rgb"
unit = 1
scale = 1000
channels = { r = 0, g = 1, b = 2, w = 3 }
fade = { register = 4, unit_ms = 1 }
latch = { register = 5, value = 1, arm = 0 }
)";

struct Sample {
  double t, r, g, b, w;
};

std::vector<Sample> read_log(const fs::path& p) {
  std::vector<Sample> out;
  std::ifstream in(p);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    const auto j = nlohmann::json::parse(line, nullptr, false);
    if (j.is_discarded()) {
      ADD_FAILURE() << "not a json line: " << line;
      continue;
    }
    out.push_back({j.at("t").get<double>(), j.at("r").get<double>(), j.at("g").get<double>(), j.at("b").get<double>(),
                   j.at("w").get<double>()});
  }
  return out;
}

class SimdevCli : public ::testing::Test {
 protected:
  void SetUp() override {
    sim_ = executable("edutainer-sim").string();
    AE_REQUIRE_PEER_IF(fs::exists(sim_), "edutainer-sim (" + sim_ + ")");
    maps_ = dir_.path() / "maps";
    fs::create_directories(maps_);
    std::ofstream(maps_ / "wb.toml") << kWirenBoardMap;
    std::ofstream(maps_ / "ledsc.toml") << kLedscMap;
    std::ofstream(maps_ / "fixtures.toml") << "[[fixture]]\nname = \"not a map\"\n";
  }

  /// Start `edutainer-sim modbus --tcp` on a free port; returns the port (0 on failure).
  int start_tcp(const std::string& map, const std::vector<std::string>& extra = {}) {
    for (int attempt = 0; attempt < 3; ++attempt) {
      const int port = free_tcp_port();
      std::vector<std::string> argv{sim_, "modbus", "--tcp", "127.0.0.1:" + std::to_string(port), "--map", map,
                                    "--maps-dir", maps_.string(), "--log", log().string()};
      argv.insert(argv.end(), extra.begin(), extra.end());
      sim_proc_ = std::make_unique<Child>(argv, dir_ / "sim.out", dir_ / "sim.err");
      if (wait_for_port(port, 5s)) return port;
      sim_proc_->stop(SIGKILL, 1s);
    }
    return 0;
  }
  [[nodiscard]] fs::path log() const { return dir_.path() / "light.jsonl"; }
  RunResult mbpoll(const std::vector<std::string>& args) {
    std::vector<std::string> argv{"mbpoll"};
    argv.insert(argv.end(), args.begin(), args.end());
    return run(argv, dir_.path(), "mbpoll" + std::to_string(runs_++), 8s);
  }
  /// SIGTERM (or `sig`) and expect a clean exit 0.
  void stop_sim(int sig = SIGTERM) {
    ASSERT_TRUE(sim_proc_);
    const auto rc = sim_proc_->stop(sig, 5s);
    ASSERT_TRUE(rc.has_value()) << "edutainer-sim did not stop on signal " << sig;
    EXPECT_EQ(*rc, 0) << sim_proc_->err();
  }

  TempDir dir_;
  std::string sim_;
  fs::path maps_;
  std::unique_ptr<Child> sim_proc_;
  int runs_ = 0;
};

// Register values printed by mbpoll: "[ref]: \tvalue".
std::vector<long> mbpoll_values(const std::string& out) {
  std::vector<long> v;
  const std::regex re{R"(\[(\d+)\]:\s+(-?\d+))"};
  for (auto it = std::sregex_iterator(out.begin(), out.end(), re); it != std::sregex_iterator(); ++it)
    v.push_back(std::stol((*it)[2]));
  return v;
}

TEST_F(SimdevCli, HelpAndListMaps) {
  auto help = run({sim_, "--help"}, dir_.path(), "help", 5s);
  ASSERT_EQ(help.code, 0);
  EXPECT_NE(help.out.find("modbus"), std::string::npos);
  EXPECT_NE(help.out.find("list-maps"), std::string::npos);
  auto mhelp = run({sim_, "modbus", "--help"}, dir_.path(), "mhelp", 5s);
  ASSERT_EQ(mhelp.code, 0);
  EXPECT_NE(mhelp.out.find("--rtu"), std::string::npos);
  auto list = run({sim_, "list-maps", "--maps-dir", maps_.string()}, dir_.path(), "list", 5s);
  ASSERT_EQ(list.code, 0) << list.err;
  EXPECT_NE(list.out.find("wb "), std::string::npos) << list.out;
  EXPECT_NE(list.out.find("test LEDSC"), std::string::npos) << list.out;
  EXPECT_EQ(list.out.find("fixtures"), std::string::npos) << list.out;  // not a map: not listed
}

TEST_F(SimdevCli, UnknownMapAndBadArgumentsFail) {
  auto bad = run({sim_, "modbus", "--tcp", "127.0.0.1:1", "--map", "nope", "--maps-dir", maps_.string()}, dir_.path(), "bad", 5s);
  ASSERT_TRUE(bad.code.has_value());
  EXPECT_EQ(*bad.code, 2);  // an unknown map is an input error (exit_codes.h)
  EXPECT_NE(bad.err.find("failed to load map \"nope\""), std::string::npos) << bad.err;
  EXPECT_NE(bad.err.find("known: ledsc, wb"), std::string::npos) << bad.err;
  auto none = run({sim_, "modbus", "--map", "wb", "--maps-dir", maps_.string()}, dir_.path(), "none", 5s);
  EXPECT_EQ(none.code, 2);  // usage: neither --tcp nor --rtu
  auto port = run({sim_, "modbus", "--tcp", "127.0.0.1:99999", "--map", "wb", "--maps-dir", maps_.string()}, dir_.path(), "port", 5s);
  EXPECT_EQ(port.code, 2);
  EXPECT_NE(port.err.find("failed to parse port"), std::string::npos) << port.err;
}

TEST_F(SimdevCli, ArgumentErrorsExitTwoNotCli11Codes) {
  // CLI11 returned 104-106 for these; common/exit_codes.h says 2.
  const std::vector<std::vector<std::string>> bad{
      {"modbus", "--tcp", "127.0.0.1:0", "--map", "wb", "--unit", "0"},
      {"modbus", "--tcp", "127.0.0.1:0", "--map", "wb", "--parity", "X"},
      {"modbus", "--tcp", "127.0.0.1:0", "--map", "wb", "--no-such-option"},
      {"modbus", "--tcp", "127.0.0.1:0", "--map", "wb", "--duration", "nan"},
      {"modbus", "--tcp", "127.0.0.1:0", "--map", "wb", "--duration", "1e300"},
      {"modbus", "--tcp", "127.0.0.1:0", "--map", "wb", "--set", "999=5"},
      {"modbus", "--tcp", "127.0.0.1:0", "--map", "wb", "--set", "13=9999"},
      {"modbus", "--tcp", "no-such-host.invalid:0", "--map", "wb"},
      {"no-such-command"},
      {}};
  int i = 0;
  for (auto args : bad) {
    args.insert(args.begin(), sim_);
    args.insert(args.end(), {"--maps-dir", maps_.string()});
    if (args.size() == 3) args.resize(1);  // no subcommand at all
    auto r = run(args, dir_.path(), "bad" + std::to_string(i++), 5s);
    ASSERT_TRUE(r.code.has_value()) << args.back();
    EXPECT_EQ(*r.code, 2) << args[1] << " " << (args.size() > 6 ? args[6] : "") << ": " << r.err;
    EXPECT_FALSE(r.err.empty());
  }
}

TEST_F(SimdevCli, QuietPrintsNothingAndLocalhostNamesTheBoundPort) {
  auto quiet = run({sim_, "modbus", "--tcp", "localhost:0", "--map", "wb", "--maps-dir", maps_.string(), "--log", "",
                    "--duration", "0.1", "-q"},
                   dir_.path(), "quiet", 5s);
  ASSERT_EQ(quiet.code, 0) << quiet.err;
  EXPECT_EQ(quiet.out, "");
  EXPECT_EQ(quiet.err, "");
  auto loud = run({sim_, "modbus", "--tcp", "localhost:0", "--map", "wb", "--maps-dir", maps_.string(), "--log", "",
                   "--duration", "0.1"},
                  dir_.path(), "loud", 5s);
  ASSERT_EQ(loud.code, 0) << loud.err;
  const std::regex re{R"(on tcp (127\.0\.0\.1|\[::1\]):([1-9]\d*)\n)"};
  EXPECT_TRUE(std::regex_search(loud.err, re)) << loud.err;
  EXPECT_EQ(loud.err.find("255.255.255.255"), std::string::npos) << loud.err;
}

TEST_F(SimdevCli, AFullStdoutIsAnErrorNotASilentlyCutLog) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  Child c{{sim_, "modbus", "--tcp", "127.0.0.1:0", "--map", "wb", "--maps-dir", maps_.string(), "--log", "-",
           "--duration", "0.2"},
          "/dev/full", dir_ / "full.err"};
  const auto rc = c.wait(5s);
  ASSERT_TRUE(rc.has_value());
  EXPECT_EQ(*rc, 1) << c.err();
  EXPECT_NE(c.err().find("failed to write stdout"), std::string::npos) << c.err();
}

TEST_F(SimdevCli, MbpollWritesGreenRedBlueAndReadsBackOverTcp) {
  AE_REQUIRE_PROGRAM("mbpoll");
  const int port = start_tcp("wb", {"--set", "13=2"});  // 20 ms fade
  ASSERT_NE(port, 0) << sim_proc_->err();
  const std::string p = std::to_string(port);
  // mbpoll references are 1-based: -r 1 is holding register 0 (G), then R, B.
  auto w = mbpoll({"-m", "tcp", "-p", p, "-a", "1", "-r", "1", "-t", "4", "-1", "127.0.0.1", "10", "20", "30"});
  ASSERT_EQ(w.code, 0) << w.out << w.err;
  EXPECT_NE(w.out.find("Written 3 references"), std::string::npos) << w.out;
  auto r = mbpoll({"-m", "tcp", "-p", p, "-a", "1", "-r", "1", "-c", "4", "-t", "4", "-1", "127.0.0.1"});
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_EQ(mbpoll_values(r.out), (std::vector<long>{10, 20, 30, 0}));
  // input registers 200-205 (references 201-206) hold "WBMRGB"
  auto sig = mbpoll({"-m", "tcp", "-p", p, "-a", "1", "-r", "201", "-c", "6", "-t", "3", "-1", "127.0.0.1"});
  ASSERT_EQ(sig.code, 0) << sig.out << sig.err;
  EXPECT_EQ(mbpoll_values(sig.out), (std::vector<long>{'W', 'B', 'M', 'R', 'G', 'B'}));
  // register 49 is not mapped: exception 2
  auto bad = mbpoll({"-m", "tcp", "-p", p, "-a", "1", "-r", "50", "-t", "4", "-1", "127.0.0.1"});
  EXPECT_NE(bad.code, 0);
  EXPECT_NE((bad.out + bad.err).find("Illegal data address"), std::string::npos) << bad.out << bad.err;
  // a fade value below the map's minimum: exception 3
  auto val = mbpoll({"-m", "tcp", "-p", p, "-a", "1", "-r", "14", "-t", "4", "-1", "127.0.0.1", "1"});
  EXPECT_NE(val.code, 0);
  EXPECT_NE((val.out + val.err).find("Illegal data value"), std::string::npos) << val.out << val.err;
  std::this_thread::sleep_for(100ms);
  stop_sim();
  const auto samples = read_log(log());
  ASSERT_GE(samples.size(), 2U);
  EXPECT_EQ(samples.front().r, 0.0);
  EXPECT_NEAR(samples.back().r, 20 / 255.0, 1e-6);
  EXPECT_NEAR(samples.back().g, 10 / 255.0, 1e-6);
  EXPECT_NEAR(samples.back().b, 30 / 255.0, 1e-6);
}

TEST_F(SimdevCli, FadeIsLoggedOverRealTime) {
  AE_REQUIRE_PROGRAM("mbpoll");
  const int port = start_tcp("wb", {"--set", "13=40", "--log-interval-ms", "20"});  // 400 ms fade
  ASSERT_NE(port, 0) << sim_proc_->err();
  auto w = mbpoll({"-m", "tcp", "-p", std::to_string(port), "-a", "1", "-r", "2", "-t", "4", "-1", "127.0.0.1", "255"});
  ASSERT_EQ(w.code, 0) << w.out << w.err;
  std::this_thread::sleep_for(800ms);
  stop_sim(SIGINT);
  const auto s = read_log(log());
  int mid = 0;
  double first_lit = -1, first_full = -1;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (i > 0) {
      EXPECT_GE(s[i].t, s[i - 1].t);
      EXPECT_GE(s[i].r, s[i - 1].r - 1e-12) << "the fade must only go up";
    }
    if (s[i].r > 0 && s[i].r < 1) ++mid;
    if (s[i].r > 0 && first_lit < 0) first_lit = s[i].t;
    if (s[i].r >= 1.0 - 1e-9 && first_full < 0) first_full = s[i].t;
  }
  EXPECT_GE(mid, 5) << "a 400 ms fade logged every 20 ms shows intermediate levels";
  ASSERT_GT(first_full, 0);
  EXPECT_NEAR(first_full - first_lit, 0.4, 0.15);
  EXPECT_NEAR(s.back().r, 1.0, 1e-9);
  EXPECT_EQ(s.back().g, 0.0);
}

TEST_F(SimdevCli, LampMapFromTheSourceTreeOnAnyFreePort) {
  AE_REQUIRE_PROGRAM("mbpoll");
  const fs::path configs = source_path("configs/devices");
  AE_SKIP_UNLESS_EXISTS(configs / "edutainer-lamp-modbus.toml");
  // Port 0: the slave binds any free port and names it on stderr.
  sim_proc_ = std::make_unique<Child>(std::vector<std::string>{sim_, "modbus", "--tcp", "127.0.0.1:0", "--map",
                                                               "edutainer-lamp-modbus", "--maps-dir", configs.string(),
                                                               "--log", log().string()},
                                      dir_ / "sim.out", dir_ / "sim.err");
  const std::regex re{R"(on tcp 127\.0\.0\.1:(\d+))"};
  std::smatch m;
  std::string err;
  const auto end = std::chrono::steady_clock::now() + 5s;
  while (std::chrono::steady_clock::now() < end) {
    err = sim_proc_->err();
    if (std::regex_search(err, m, re)) break;
    std::this_thread::sleep_for(20ms);
  }
  ASSERT_TRUE(std::regex_search(err, m, re)) << err;
  const std::string p = m[1];
  EXPECT_NE(err.find("edutainer lamp modbus emulator"), std::string::npos) << err;
  // Holding 0-6: R, G, B, W, fade 0 ms, mode external, commit.
  auto w = mbpoll({"-m", "tcp", "-p", p, "-a", "1", "-r", "1", "-t", "4", "-1", "127.0.0.1", "0", "65535", "0", "0", "0", "0", "1"});
  ASSERT_EQ(w.code, 0) << w.out << w.err;
  // Input 7-10 (references 8-11): the levels shown now.
  auto r = mbpoll({"-m", "tcp", "-p", p, "-a", "1", "-r", "8", "-c", "4", "-t", "3", "-1", "127.0.0.1"});
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_EQ(mbpoll_values(r.out), (std::vector<long>{0, 65535, 0, 0}));
  std::this_thread::sleep_for(100ms);
  stop_sim();
  const auto s = read_log(log());
  ASSERT_GE(s.size(), 2U);
  EXPECT_NEAR(s.back().g, 1.0, 1e-9);
  EXPECT_EQ(s.back().r, 0.0);
}

// The pymodbus client script: each check prints one "ok <name>" or "fail <name> <detail>" line.
constexpr const char* kPymodbusClient = R"PY(
import sys
from pymodbus.client import ModbusTcpClient
port = int(sys.argv[1])
a = ModbusTcpClient("127.0.0.1", port=port, timeout=2)
b = ModbusTcpClient("127.0.0.1", port=port, timeout=2)
def check(name, cond, detail=""):
    print(("ok " if cond else "fail ") + name + ("" if cond else " " + str(detail)))
check("connect", a.connect() and b.connect())
r = a.write_registers(0, [1000, 0, 500, 0, 100], slave=1)        # R G B W, transition 100 ms
check("write colour", not r.isError(), r)
r = b.read_holding_registers(0, 6, slave=1)                       # the second client sees it
check("read staged", not r.isError() and r.registers == [1000, 0, 500, 0, 100, 0], r)
r = a.write_register(5, 1, slave=1)                               # live mode: apply
check("latch", not r.isError(), r)
r = b.read_holding_registers(40, 1, slave=1)
check("unmapped read is an exception", r.isError() and getattr(r, "exception_code", 0) == 2, r)
r = a.write_register(0, 1001, slave=1)
check("value above scale is an exception", r.isError() and getattr(r, "exception_code", 0) == 3, r)
a.close(); b.close()
)PY";

TEST_F(SimdevCli, PymodbusClientsDriveTheLatchedDimmer) {
  AE_REQUIRE_PYMODBUS();
  const std::string python = kSystemPython;
  std::ofstream(dir_ / "client.py") << kPymodbusClient;
  const int port = start_tcp("ledsc");
  ASSERT_NE(port, 0) << sim_proc_->err();
  auto r = run({python, (dir_ / "client.py").string(), std::to_string(port)}, dir_.path(), "client", 15s);
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_EQ(r.out.find("fail"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("ok value above scale is an exception"), std::string::npos) << r.out;
  std::this_thread::sleep_for(200ms);
  stop_sim();
  const auto s = read_log(log());
  ASSERT_GE(s.size(), 2U);
  EXPECT_NEAR(s.back().r, 1.0, 1e-9);
  EXPECT_NEAR(s.back().b, 0.5, 1e-9);
  // Nothing lit before the latch: every sample before the first lit one is dark, and the first
  // lit one already belongs to the 100 ms transition.
  for (const auto& x : s) {
    if (x.r > 0) {
      EXPECT_NEAR(x.b, x.r / 2, 1e-6);
      break;
    }
  }
}

TEST_F(SimdevCli, MbpollRtuOverASocatPtyPair) {
  AE_REQUIRE_PROGRAM("mbpoll");
  AE_REQUIRE_PROGRAM("socat");
  const fs::path a = dir_ / "ttyV0", b = dir_ / "ttyV1";
  Child socat{{"socat", "-d", "-d", "pty,raw,echo=0,link=" + a.string(), "pty,raw,echo=0,link=" + b.string()},
              dir_ / "socat.out", dir_ / "socat.err"};
  ASSERT_TRUE(wait_for_path(a, 5s) && wait_for_path(b, 5s)) << socat.err();
  sim_proc_ = std::make_unique<Child>(std::vector<std::string>{sim_, "modbus", "--rtu", a.string(), "--baud", "19200",
                                                               "--parity", "N", "--unit", "7", "--map", "wb", "--maps-dir",
                                                               maps_.string(), "--set", "13=2", "--log", log().string()},
                                      dir_ / "sim.out", dir_ / "sim.err");
  // The slave prints its "listening" line once the port is open.
  const auto end = std::chrono::steady_clock::now() + 5s;
  while (sim_proc_->err().find("on rtu") == std::string::npos && std::chrono::steady_clock::now() < end)
    std::this_thread::sleep_for(20ms);
  ASSERT_NE(sim_proc_->err().find("on rtu"), std::string::npos) << sim_proc_->err();
  // mbpoll's RTU default is 8E1: -P none matches our 8N1.
  auto w = mbpoll({"-m", "rtu", "-b", "19200", "-P", "none", "-a", "7", "-t", "4", "-r", "1", "-1", b.string(), "0", "255", "0"});
  ASSERT_EQ(w.code, 0) << w.out << w.err;
  auto r = mbpoll({"-m", "rtu", "-b", "19200", "-P", "none", "-a", "7", "-t", "4", "-r", "1", "-c", "3", "-1", b.string()});
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_EQ(mbpoll_values(r.out), (std::vector<long>{0, 255, 0}));
  // A request to another unit gets no answer on RTU: mbpoll times out.
  auto other = mbpoll({"-m", "rtu", "-b", "19200", "-P", "none", "-a", "8", "-o", "0.3", "-t", "4", "-r", "1", "-1", b.string()});
  EXPECT_NE(other.code, 0);
  std::this_thread::sleep_for(100ms);
  stop_sim();
  socat.stop(SIGTERM, 3s);
  const auto s = read_log(log());
  ASSERT_GE(s.size(), 2U);
  EXPECT_NEAR(s.back().r, 1.0, 1e-9);  // G, R, B order: R = 255
  EXPECT_EQ(s.back().g, 0.0);
}

}  // namespace
}  // namespace ae::test
