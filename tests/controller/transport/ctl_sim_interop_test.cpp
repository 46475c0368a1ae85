// SPDX-License-Identifier: GPL-2.0-or-later
// The real client path (registry -> map driver -> LibmodbusLink) against the project's own
// Modbus slave, edutainer-sim (skipped when it is not built, failed under CI=true): the signature check at open, a
// colour with a device fade, and the read-back; a visitor button held with --press and one
// pressed by Debian's mbpoll writing the coil (FC05).
#include <gtest/gtest.h>

#include <filesystem>

#include "controller/devices/button.h"
#include "controller/devices/registry.h"
#include "controller/devices/system_links.h"
#include "controller/devices/writer.h"
#include "tests/support/net.h"
#include "tests/support/paths.h"
#include "tests/support/peers.h"
#include "tests/support/process.h"

namespace ae::controller {
namespace {

using namespace std::chrono_literals;

std::string sim_binary() { return test::executable("edutainer-sim").string(); }

std::filesystem::path devices_dir() { return test::source_path("configs/devices"); }

TEST(CtlSimInterop, MapDriverAgainstEdutainerSim) {
  const std::string sim = sim_binary();
  AE_REQUIRE_PEER_IF(std::filesystem::exists(sim), "edutainer-sim (" + sim + ")");
  const int port = test::free_tcp_port();
  test::Child server{{sim, "modbus", "--tcp", "127.0.0.1:" + std::to_string(port), "--map", "wirenboard-mrgb",
                      "--maps-dir", devices_dir().string(), "--log", "/dev/null"}};
  ASSERT_TRUE(test::wait_for_port(port));
  SystemLinks links;
  Catalogue cat;
  auto address = parse_address("modbus-tcp://127.0.0.1:" + std::to_string(port) + "/1?map=wirenboard-mrgb");
  ASSERT_TRUE(address.ok());
  auto driver = make_driver(default_registry(), *address, DriverContext{links, cat, devices_dir(), {}});
  ASSERT_TRUE(driver.ok()) << driver.error().message();
  Writer writer{**driver};
  const fw::Rgbw16 red{fw::kLevelMax, 0, 0, 0};
  writer.submit({red, 200ms});
  (void)writer.tick(SteadyClock{}.now());
  ASSERT_EQ(writer.health().state, HealthState::ok) << writer.health().last_error;  // signature "WBMRGB" matched
  auto back = (*driver)->read();
  ASSERT_TRUE(back.ok()) << back.error().message();
  EXPECT_EQ(*back, red);
}

TEST(CtlSimInterop, WrongMapFailsTheSignatureCheck) {
  const std::string sim = sim_binary();
  AE_REQUIRE_PEER_IF(std::filesystem::exists(sim), "edutainer-sim (" + sim + ")");
  const int port = test::free_tcp_port();
  test::Child server{{sim, "modbus", "--tcp", "127.0.0.1:" + std::to_string(port), "--map", "ledsc-rgbw", "--maps-dir",
                      devices_dir().string(), "--log", "/dev/null"}};
  ASSERT_TRUE(test::wait_for_port(port));
  SystemLinks links;
  Catalogue cat;
  auto address = parse_address("modbus-tcp://127.0.0.1:" + std::to_string(port) + "/1?map=wirenboard-mrgb");
  auto driver = make_driver(default_registry(), *address, DriverContext{links, cat, devices_dir(), {}});
  ASSERT_TRUE(driver.ok());
  const Status s = (*driver)->open();
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message().find("failed to open modbus-tcp://127.0.0.1:" + std::to_string(port) + "/1 as "),
            std::string::npos)
      << s.error().message();
}

TEST(CtlSimInterop, ButtonsAgainstEdutainerSim) {
  const std::string sim = sim_binary();
  AE_REQUIRE_PEER_IF(std::filesystem::exists(sim), "edutainer-sim (" + sim + ")");
  AE_REQUIRE_PROGRAM("mbpoll");
  const int port = test::free_tcp_port();
  const std::string unit = "modbus-tcp://127.0.0.1:" + std::to_string(port) + "/1";
  test::Child server{{sim, "modbus", "--tcp", "127.0.0.1:" + std::to_string(port), "--map", "wirenboard-mrgb",
                      "--maps-dir", devices_dir().string(), "--log", "/dev/null", "--press", "0"}};
  ASSERT_TRUE(test::wait_for_port(port));
  SystemLinks links;
  Button held{*parse_button_address(unit + "?discrete=0"), links};
  auto down = held.poll();
  ASSERT_TRUE(down.ok()) << down.error().message();
  EXPECT_TRUE(*down);

  Button coil{*parse_button_address(unit + "?coil=0"), links};
  auto up = coil.poll();
  ASSERT_TRUE(up.ok()) << up.error().message();
  EXPECT_FALSE(*up);
  // mbpoll references are 1-based: reference 1 is coil 0; -t 0 = coils, -1 = one write.
  const auto pressed =
      test::run_command("mbpoll -m tcp -p " + std::to_string(port) + " -a 1 -t 0 -r 1 -1 -o 2 127.0.0.1 1");
  ASSERT_EQ(pressed.exit_code, 0) << pressed.output;
  auto now_down = coil.poll();
  ASSERT_TRUE(now_down.ok()) << now_down.error().message();
  EXPECT_TRUE(*now_down);

  // An input the unit does not have: the exception names itself, the link stays open.
  Button missing{*parse_button_address(unit + "?discrete=3"), links};
  auto none = missing.poll();
  ASSERT_FALSE(none.ok());
  EXPECT_EQ(none.error().kind(), ErrorKind::invalid_input);
  EXPECT_NE(none.error().message().find("Illegal data address"), std::string::npos) << none.error().message();
  EXPECT_TRUE(missing.is_open());

  // The unit goes away: the button says so and is closed for a reopen.
  server.stop(SIGTERM, 2s);
  auto gone = held.poll();
  ASSERT_FALSE(gone.ok());
  EXPECT_FALSE(held.is_open());
}

}  // namespace
}  // namespace ae::controller
