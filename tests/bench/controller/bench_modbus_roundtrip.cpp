// SPDX-License-Identifier: GPL-2.0-or-later
// Set-colour round trip over Modbus TCP on loopback (driver -> encoder -> LibmodbusLink -> server
// and back), p50/p99 over N iterations, against edutainer-sim (or pymodbus when the simulator is
// not built); plus the encoders' cost per frame.
//   bench_modbus_roundtrip [--sim PATH|--pymodbus] [--iterations N] [--map NAME]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "common/config/devices/device_configs.h"
#include "common/files/read_file.h"
#include "controller/devices/catalogue.h"
#include "controller/devices/drivers.h"
#include "controller/devices/system_links.h"
#include "firmware_iface/devices/blink1/blink1_protocol.h"
#include "firmware_iface/devices/kuando/kuando_protocol.h"
#include "firmware_iface/modbus_map.h"
#include "tests/support/net.h"
#include "tests/support/paths.h"
#include "tests/support/process.h"

namespace {

using Clock = std::chrono::steady_clock;
using namespace ae;
using namespace ae::controller;

double percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(std::lround(p * static_cast<double>(v.size() - 1))))];
}

template <typename F>
double ns_per_call(F&& f, int n) {
  const auto t0 = Clock::now();
  for (int i = 0; i < n; ++i) f(i);
  return double(std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now() - t0).count()) / n;
}

}  // namespace

int main(int argc, char** argv) {
  std::string sim = ae::test::executable("edutainer-sim").string();
  bool pymodbus = false;
  int iterations = 2000;
  std::string map_name = "wirenboard-mrgb";
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--sim" && i + 1 < argc) sim = argv[++i];
    else if (a == "--pymodbus") pymodbus = true;
    else if (a == "--iterations" && i + 1 < argc) iterations = std::max(10, std::atoi(argv[++i]));
    else if (a == "--map" && i + 1 < argc) map_name = argv[++i];
    else {
      std::fprintf(stderr, "usage: bench_modbus_roundtrip [--sim PATH|--pymodbus] [--iterations N] [--map NAME]\n");
      return 2;
    }
  }
  const auto dir = default_devices_dir();
  auto text = files::read_file(dir / (map_name + ".toml"));
  if (!text) {
    std::fprintf(stderr, "%s\n", text.error().message().c_str());
    return 1;
  }
  auto map = config::parse_modbus_map(*text, map_name);
  if (!map) {
    std::fprintf(stderr, "%s\n", map.error().message().c_str());
    return 1;
  }

  const int port = ae::test::free_tcp_port();
  if (!pymodbus && !std::filesystem::exists(sim)) pymodbus = true;
  const std::string server = pymodbus ? "pymodbus 3.0 (tests/controller/peers/modbus_server.py)" : "edutainer-sim " + sim;
  const std::string peers = ae::test::source_path("tests/controller/peers").string();
  ae::test::Child server_process{
      pymodbus ? std::vector<std::string>{"/usr/bin/python3", peers + "/modbus_server.py", "tcp", std::to_string(port)}
               : std::vector<std::string>{sim, "modbus", "--tcp", "127.0.0.1:" + std::to_string(port), "--map",
                                          map_name, "--log", "/dev/null"}};
  (void)ae::test::wait_for_port(port);

  SystemLinks links;
  ModbusEndpoint e;
  e.host = "127.0.0.1";
  e.port = std::uint16_t(port);
  e.unit = map->unit;
  DriverOptions opt;
  opt.modbus_check_signature = !pymodbus;
  auto driver = make_modbus_map_driver(links, "modbus-tcp://127.0.0.1:" + std::to_string(port) + "/1", e, *map, opt);
  if (Status s = driver->open(); !s) {
    std::fprintf(stderr, "%s\n", s.error().message().c_str());
    return 1;
  }
  std::vector<double> set_us;
  std::vector<double> read_us;
  set_us.reserve(std::size_t(iterations));
  int errors = 0;
  for (int i = 0; i < iterations + 50; ++i) {
    const fw::Rgbw16 c{std::uint16_t(i * 257), std::uint16_t(65535 - i), 0, 0};
    const auto t0 = Clock::now();
    const Status s = driver->write({c, std::chrono::milliseconds(0)});
    const auto t1 = Clock::now();
    auto r = driver->read();
    const auto t2 = Clock::now();
    if (!s || !r) ++errors;
    if (i < 50) continue;  // warm-up
    set_us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
    read_us.push_back(std::chrono::duration<double, std::micro>(t2 - t1).count());
  }
  driver->close();
  server_process.kill();

  std::printf("server: %s, map %s (%zu register write frames per set)\n", server.c_str(), map_name.c_str(),
              fw::modbus::encode_colour(*map, {1, 2, 3, 0}, std::chrono::milliseconds(0)).size());
  std::printf("set colour round trip (%d iterations): p50 %.1f us  p99 %.1f us  max %.1f us  errors %d\n", iterations,
              percentile(set_us, 0.5), percentile(set_us, 0.99), percentile(set_us, 1.0), errors);
  std::printf("read colour round trip:                 p50 %.1f us  p99 %.1f us\n", percentile(read_us, 0.5),
              percentile(read_us, 0.99));

  volatile std::uint32_t sink = 0;
  const int n = 1000000;
  const double modbus_ns = ns_per_call(
      [&](int i) {
        const auto w = fw::modbus::encode_colour(*map, {std::uint16_t(i), 2, 3, 0}, std::chrono::milliseconds(0));
        sink = sink + w.front().values.front();
      },
      n);
  const double blink1_ns = ns_per_call(
      [&](int i) { sink = sink + fw::blink1::encode(fw::blink1::FadeTo{{std::uint8_t(i), 2, 3}, std::chrono::milliseconds(i & 1023), 0})[2]; },
      n);
  const double kuando_ns = ns_per_call(
      [&](int i) { sink = sink + fw::kuando::encode(fw::kuando::steady_colour({std::uint8_t(i % 101), 2, 3}))[63]; }, n);
  std::printf("encoder cost per frame: modbus map %.0f ns, blink1 fade %.0f ns, kuando report %.0f ns\n", modbus_ns,
              blink1_ns, kuando_ns);
  return (errors == 0 && percentile(set_us, 0.99) < 2000.0) ? 0 : 1;
}
