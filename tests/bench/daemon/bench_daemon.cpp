// SPDX-License-Identifier: GPL-2.0-or-later
// edutainerd with 8 stations, each on its own `edutainer-sim modbus` over loopback TCP (issue 8 §8):
//   1. in process (the daemon's Service): operator command -> device write acknowledged, p50/p99
//      over N reveals, called on Control and sent as HTTP requests to the API; frame lateness at 50 Hz (wake-up after
//      the absolute deadline), p50/p99/max;
//   2. the edutainerd process on the same show: CPU over a steady stretch (% of one core), RSS.
//   bench_daemon [--reveals N] [--idle-s S]
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#if AE_BENCH_HTTP
#include <httplib.h>

#include "daemon/api/http_api.h"
#include "daemon/service/service_control.h"
#endif

#include "controller/devices/system_links.h"
#include "daemon/service/service.h"
#include "tests/support/net.h"
#include "tests/support/paths.h"
#include "tests/support/process.h"

namespace {

using namespace std::chrono_literals;
using Steady = std::chrono::steady_clock;
constexpr int kStations = 8;

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(std::lround(p * static_cast<double>(v.size() - 1))))];
}

std::string show_text(const std::vector<int>& ports) {
  std::ostringstream s;
  s << "[api]\nlisten = \"127.0.0.1:0\"\n\n";
  for (int i = 0; i < kStations; ++i)
    s << "[[station]]\nname = \"s" << i << "\"\nlights = [ { address = \"modbus-tcp://127.0.0.1:" << ports[i]
      << "/1?map=wirenboard-mrgb\" } ]\nprogram = \"rgb\"\n\n";
  // long steps: the benchmark measures the daemon at rest and its reaction to commands
  s << "[program.rgb]\nsteps = [\n  { light = \"red\", dwell_ms = 600000, fade_ms = 500 },\n"
    << "  { light = \"green\", dwell_ms = 600000, fade_ms = 500 },\n]\n";
  return s.str();
}

std::uint64_t writes_of(ae::daemon::Service& s, int station) {
  return s.state()["stations"][station]["devices"][0]["writes"].get<std::uint64_t>();
}

// utime + stime of a process in clock ticks, and its VmRSS in kB.
double cpu_ticks(pid_t pid) {
  const std::string text = ae::test::read_text("/proc/" + std::to_string(pid) + "/stat");
  const auto close = text.rfind(')');
  std::istringstream rest(text.substr(close + 2));
  std::string field;
  double utime = 0, stime = 0;
  for (int i = 3; i <= 15 && rest >> field; ++i) {
    if (i == 14) utime = std::stod(field);
    if (i == 15) stime = std::stod(field);
  }
  return utime + stime;
}

long rss_kb(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("VmRSS:", 0) == 0) return std::atol(line.c_str() + 6);
  return -1;
}

}  // namespace

int main(int argc, char** argv) {
  int reveals = 400;
  double idle_s = 10;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (std::strcmp(argv[i], "--reveals") == 0) reveals = std::max(1, std::atoi(argv[i + 1]));
    if (std::strcmp(argv[i], "--idle-s") == 0) idle_s = std::max(1.0, std::atof(argv[i + 1]));
  }
  char tmpl[] = "/tmp/bench_daemon.XXXXXX";
  const std::filesystem::path dir = ::mkdtemp(tmpl);
  const auto devices = ae::test::source_path("configs/devices");

  std::vector<int> ports;
  std::vector<std::unique_ptr<ae::test::Child>> sims;
  for (int i = 0; i < kStations; ++i) {
    const int port = ae::test::free_tcp_port();
    ports.push_back(port);
    sims.push_back(std::make_unique<ae::test::Child>(std::vector<std::string>{
        ae::test::executable("edutainer-sim").string(), "modbus", "--tcp", "127.0.0.1:" + std::to_string(port), "--map",
        "wirenboard-mrgb", "--log", (dir / ("light" + std::to_string(i) + ".jsonl")).string(), "-q", "--maps-dir",
        devices.string()}));
    if (!ae::test::wait_for_port(port)) {
      std::fprintf(stderr, "edutainer-sim did not listen on %d\n", port);
      return 1;
    }
  }
  const auto show = dir / "show.toml";
  std::ofstream(show) << show_text(ports);

  // ---- 1. in process ----
  ae::controller::SystemLinks links;
  ae::daemon::ServiceOptions options;
  options.config = show;
  options.devices_dir = devices;
  auto created = ae::daemon::Service::create(options, links);
  if (!created) {
    std::fprintf(stderr, "%s\n", created.error().message().c_str());
    return 1;
  }
  auto& service = **created;
  std::thread loop([&] { (void)service.run(nullptr); });
  while (!service.ready()) std::this_thread::sleep_for(10ms);
  std::this_thread::sleep_for(1s);

  std::vector<double> latency_ms;
  for (int i = 0; i < reveals; ++i) {
    const int station = i % kStations;
    ae::show::RevealRequest r;
    r.light = (i / kStations) % 2 == 0 ? "blue" : "red";
    r.hold = 600s;
    const auto before = writes_of(service, station);
    const auto t0 = Steady::now();
    if (!service.reveal("s" + std::to_string(station), r)) return 1;
    while (writes_of(service, station) == before && Steady::now() - t0 < 1s) std::this_thread::sleep_for(20us);
    latency_ms.push_back(std::chrono::duration<double, std::milli>(Steady::now() - t0).count());
    std::this_thread::sleep_for(5ms);
  }
  std::vector<double> http_ms;
#if AE_BENCH_HTTP
  ae::daemon::ServiceControl control{service};
  ae::show::ApiConfig api_config;
  api_config.listen = "127.0.0.1:0";
  ae::daemon::HttpApi api{control, api_config};
  if (auto started = api.start(); !started) {
    std::fprintf(stderr, "%s\n", started.error().message().c_str());
    return 1;
  }
  const auto colon = api.address().rfind(':');
  httplib::Client client("127.0.0.1", std::atoi(api.address().c_str() + colon + 1));
  client.set_keep_alive(true);
  client.set_tcp_nodelay(true);
  for (int i = 0; i < reveals; ++i) {
    const int station = i % kStations;
    const std::string body =
        std::string(R"({"hold_ms": 600000, "light": ")") + ((i / kStations) % 2 == 0 ? "blue" : "red") + "\"}";
    const auto before = writes_of(service, station);
    const auto t0 = Steady::now();
    auto r = client.Post("/api/v1/stations/s" + std::to_string(station) + "/reveal", body, "application/json");
    if (!r || r->status != 200) {
      std::fprintf(stderr, "reveal over HTTP failed\n");
      return 1;
    }
    while (writes_of(service, station) == before && Steady::now() - t0 < 1s) std::this_thread::sleep_for(20us);
    http_ms.push_back(std::chrono::duration<double, std::milli>(Steady::now() - t0).count());
    std::this_thread::sleep_for(5ms);
  }
  api.stop();
#endif
  std::this_thread::sleep_for(std::chrono::duration<double>(idle_s));
  std::vector<double> late_ms;
  for (const auto l : service.frame_lateness()) late_ms.push_back(std::chrono::duration<double, std::milli>(l).count());
  service.request_stop();
  loop.join();

  // ---- 2. the edutainerd process ----
  ae::test::Child daemon{
      {ae::test::executable("edutainerd").string(), "--config", show.string(), "--devices-dir", devices.string()},
      {},
      dir / "edutainerd.err"};
  std::this_thread::sleep_for(3s);
  const double ticks0 = cpu_ticks(daemon.pid());
  const auto w0 = Steady::now();
  std::this_thread::sleep_for(std::chrono::duration<double>(idle_s));
  const double ticks1 = cpu_ticks(daemon.pid());
  const double wall = std::chrono::duration<double>(Steady::now() - w0).count();
  const double cpu_pct = 100.0 * (ticks1 - ticks0) / static_cast<double>(::sysconf(_SC_CLK_TCK)) / wall;
  const long rss = rss_kb(daemon.pid());
  daemon.stop(SIGTERM, 10s);

  std::printf("stations: %d (edutainer-sim modbus, wirenboard-mrgb, loopback TCP)\n", kStations);
  std::printf("command -> device write acknowledged: p50 %.3f ms, p99 %.3f ms, max %.3f ms (%zu reveals)\n",
              percentile(latency_ms, 0.5), percentile(latency_ms, 0.99),
              *std::max_element(latency_ms.begin(), latency_ms.end()), latency_ms.size());
  if (!http_ms.empty())
    std::printf("HTTP reveal -> device write acknowledged: p50 %.3f ms, p99 %.3f ms, max %.3f ms (%zu requests)\n",
                percentile(http_ms, 0.5), percentile(http_ms, 0.99), *std::max_element(http_ms.begin(), http_ms.end()),
                http_ms.size());
  std::printf("frame lateness at 50 Hz: p50 %.3f ms, p99 %.3f ms, max %.3f ms (%zu frames)\n", percentile(late_ms, 0.5),
              percentile(late_ms, 0.99), late_ms.empty() ? NAN : *std::max_element(late_ms.begin(), late_ms.end()),
              late_ms.size());
  std::printf("edutainerd steady: CPU %.2f %% of one core over %.1f s, RSS %.1f MB\n", cpu_pct, wall,
              static_cast<double>(rss) / 1024.0);
  std::error_code ec;
  std::filesystem::remove_all(dir, ec);
  return 0;
}
