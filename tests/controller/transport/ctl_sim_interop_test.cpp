// SPDX-License-Identifier: GPL-2.0-or-later
// The real client path (registry -> map driver -> LibmodbusLink) against the project's own
// Modbus slave, edutainer-sim (skipped when it is not built, failed under CI=true): the signature check at open, a
// colour with a device fade, and the read-back.
#include <gtest/gtest.h>

#include <filesystem>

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

}  // namespace
}  // namespace ae::controller
