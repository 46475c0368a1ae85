// SPDX-License-Identifier: GPL-2.0-or-later
// edutainer-sim's commands in process: --set writes the register as a master would (no silent
// ignore, clamp or side storage), --duration refuses nan, inf, huge and negative values, every
// option is checked against the one list of accepted values, usage errors exit 2, and a light
// log that cannot be written (/dev/full) ends the run with exit 1 and a message.
#include <gtest/gtest.h>

#include <cmath>
#include <csignal>
#include <filesystem>
#include <limits>
#include <sstream>

#include "common/exit_codes.h"
#include "sim/cli/commands.h"
#include "sim/devices/light_log.h"
#include "sim/devices/map_library.h"
#include "sim/devices/modbus_dimmer_emulator.h"
#include "sim/server/modbus_sim.h"
#include "tests/support/paths.h"

namespace ae::sim {
namespace {

using namespace std::chrono_literals;

std::filesystem::path maps_dir() { return ae::test::source_dir() / "configs" / "devices"; }

cli::ModbusArgs wb_args() {
  cli::ModbusArgs a;
  a.tcp = "127.0.0.1:0";
  a.map = "wirenboard-mrgb";
  a.maps_dir = maps_dir();
  a.log = "";
  a.duration_s = 0.05;
  a.quiet = true;
  return a;
}

int run(const cli::ModbusArgs& a, std::string& err) {
  static volatile std::sig_atomic_t never = 0;
  std::ostringstream e;
  const int rc = cli::run_modbus(a, never, e);
  err = e.str();
  return rc;
}

TEST(SimcliSet, SettingsAreWritesTheUnitAccepts) {
  auto map = load_map(maps_dir(), "wirenboard-mrgb");
  ASSERT_TRUE(map.ok()) << map.error().message();
  FakeClock clock;
  ModbusDimmerEmulator dev{*map, clock, {}};
  const std::vector<RegisterSetting> settings{{13, 100}, {1, 200}};  // fade given first: applied last
  ASSERT_TRUE(apply_register_settings(dev, *map, settings).ok());
  EXPECT_EQ(dev.holding(1), 200);  // was ignored: the channel registers were reset after --set
  EXPECT_EQ(dev.holding(13), 100);
  clock.advance(20ms);  // the fade minimum, not the 1 s set for later writes
  EXPECT_NEAR(dev.light_at(clock.now()).r, 200 / 255.0, 1e-9);
}

TEST(SimcliSet, WhatTheUnitRefusesIsAnError) {
  auto map = load_map(maps_dir(), "wirenboard-mrgb");
  ASSERT_TRUE(map.ok());
  FakeClock clock;
  for (const RegisterSetting s : {RegisterSetting{13, 9999}, RegisterSetting{999, 5}, RegisterSetting{1, 256}}) {
    ModbusDimmerEmulator dev{*map, clock, {}};
    const std::vector<RegisterSetting> one{s};
    const Status st = apply_register_settings(dev, *map, one);
    ASSERT_FALSE(st.ok()) << s.address << "=" << s.value;
    EXPECT_EQ(st.error().kind(), ErrorKind::invalid_input);
    EXPECT_NE(st.error().message().find("--set " + std::to_string(s.address) + "=" + std::to_string(s.value)),
              std::string::npos)
        << st.error().message();
  }
  // Through the command: exit 2 and the reason, before anything listens.
  for (const char* item : {"13=9999", "999=5", "1=x", "=5", "1=", "70000=1", "1=2=3", "-1=5"}) {
    auto a = wb_args();
    a.set = {item};
    std::string err;
    EXPECT_EQ(run(a, err), kExitUsage) << item << ": " << err;
    EXPECT_NE(err.find("--set"), std::string::npos) << err;
  }
}

TEST(SimcliPress, AHeldButtonIsAnInputTheUnitHas) {
  auto a = wb_args();
  a.press = {0};
  std::string err;
  EXPECT_EQ(run(a, err), kExitOk) << err;
  for (const int input : {-1, 65536, 1, 9999}) {  // out of range, or an input the dimmer does not have
    auto b = wb_args();
    b.press = {input};
    EXPECT_EQ(run(b, err), kExitUsage) << input << ": " << err;
    EXPECT_NE(err.find("--press"), std::string::npos) << err;
  }
  auto lamp = wb_args();
  lamp.map = "edutainer-lamp-modbus";  // the lamp has no discrete inputs at all
  lamp.press = {0};
  EXPECT_EQ(run(lamp, err), kExitUsage) << err;
  EXPECT_NE(err.find("has no such discrete input"), std::string::npos) << err;
}

TEST(SimcliDuration, NonFiniteHugeAndNegativeAreRefused) {
  for (double d : {std::nan(""), std::numeric_limits<double>::infinity(), 1e300, -1.0, 4e7}) {
    auto a = wb_args();
    a.duration_s = d;
    std::string err;
    EXPECT_EQ(run(a, err), kExitUsage) << d;
    EXPECT_NE(err.find("--duration"), std::string::npos) << err;
  }
  auto a = wb_args();  // 0.05 s: serves and stops by itself
  std::string err;
  const auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(run(a, err), kExitOk) << err;
  const auto took = std::chrono::steady_clock::now() - start;
  EXPECT_GE(took, 40ms);
  EXPECT_LT(took, 5s);
  EXPECT_TRUE(err.empty()) << err;  // --quiet
}

TEST(SimcliArgs, EveryListedValueIsAcceptedAndOthersAreUsageErrors) {
  for (std::string_view p : cli::kParities) {
    auto a = wb_args();
    a.parity = std::string(p);
    EXPECT_TRUE(cli::validate(a).ok()) << p;
  }
  struct Bad {
    const char* what;
    void (*change)(cli::ModbusArgs&);
  };
  const Bad bad[] = {
      {"--parity", [](cli::ModbusArgs& a) { a.parity = "X"; }},
      {"--response", [](cli::ModbusArgs& a) { a.response = "cubic"; }},
      {"--unit", [](cli::ModbusArgs& a) { a.unit = 248; }},
      {"--baud", [](cli::ModbusArgs& a) { a.baud = 0; }},
      {"--stop-bits", [](cli::ModbusArgs& a) { a.stop_bits = 3; }},
      {"--log-interval-ms", [](cli::ModbusArgs& a) { a.log_interval_ms = 0; }},
      {"--tcp", [](cli::ModbusArgs& a) { a.rtu = "/dev/null"; }},  // both
  };
  for (const Bad& b : bad) {
    auto a = wb_args();
    b.change(a);
    const Status st = cli::validate(a);
    ASSERT_FALSE(st.ok()) << b.what;
    EXPECT_EQ(st.error().kind(), ErrorKind::invalid_input);
    EXPECT_NE(st.error().message().find(b.what), std::string::npos) << st.error().message();
    std::string err;
    EXPECT_EQ(run(a, err), kExitUsage) << b.what;
  }
  EXPECT_EQ(cli::join(cli::kParities), "N|E|O");
}

TEST(SimcliTcp, AnUnresolvableHostIsAUsageErrorAndLocalhostReportsTheBoundAddress) {
  auto a = wb_args();
  a.tcp = "no-such-host.invalid:1502";
  std::string err;
  EXPECT_EQ(run(a, err), kExitUsage) << err;
  EXPECT_NE(err.find("failed to resolve host \"no-such-host.invalid\""), std::string::npos) << err;

  a = wb_args();
  a.tcp = "localhost:0";
  a.quiet = false;
  EXPECT_EQ(run(a, err), kExitOk) << err;
  EXPECT_EQ(err.find("255.255.255.255"), std::string::npos) << err;
  EXPECT_TRUE(err.find("on tcp 127.0.0.1:") != std::string::npos || err.find("on tcp [::1]:") != std::string::npos)
      << err;
  EXPECT_EQ(err.find(":0\n"), std::string::npos) << err;  // the real port, not the one asked for
}

TEST(SimcliLog, AFullDiskIsReportedAndExitsNonZero) {
  if (!std::filesystem::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  auto a = wb_args();
  a.log = "/dev/full";
  std::string err;
  EXPECT_EQ(run(a, err), kExitFailure);
  EXPECT_NE(err.find("failed to write log file /dev/full"), std::string::npos) << err;
  EXPECT_NE(err.find("No space left on device"), std::string::npos) << err;

  std::FILE* full = std::fopen("/dev/full", "w");
  ASSERT_NE(full, nullptr);
  LightLogger log{full, 50ms, "stdout"};
  const Status st = log.sample(ClockTime{0}, LightState{1, 0, 0, 0}, true);
  std::fclose(full);
  ASSERT_FALSE(st.ok());
  EXPECT_EQ(st.error().kind(), ErrorKind::io);
  EXPECT_NE(st.error().message().find("failed to write stdout"), std::string::npos) << st.error().message();
}

}  // namespace
}  // namespace ae::sim
