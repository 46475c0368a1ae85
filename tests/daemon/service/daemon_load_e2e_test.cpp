// SPDX-License-Identifier: GPL-2.0-or-later
// 200 concurrent HTTP clients against the real edutainerd (not a fake Control), on loopback
// only: the knee on edutainer-sim over Modbus TCP, the hand on a sim: light. Bounded: 200
// clients x 5 requests, each client on its own connection, the whole burst within 20 s. Every
// answer is valid (200 with JSON or the page) or a clear 503/429; the frame loop keeps its
// 50 Hz grid (at most kMissedBound missed frames over the burst, read from the state's
// `frames`); the light still follows commands and the daemon serves afterwards.
#include <gtest/gtest.h>
#include <httplib.h>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <nlohmann/json.hpp>
#include <regex>
#include <thread>

#include "tests/daemon/service/daemon_test_support.h"
#include "tests/support/net.h"
#include "tests/support/paths.h"
#include "tests/support/process.h"
#include "tests/support/shared_data.h"

namespace {

using namespace std::chrono_literals;
namespace td = ae::test::daemon;
using ae::test::Child;

constexpr int kClients = 200;
constexpr int kRequests = 5;
// 10 frames = 200 ms of a 50 Hz loop over a burst of about a second on 2 shared cores: a bound a
// loaded CI machine keeps; a frame loop that waited on the HTTP workers would miss far more.
constexpr std::uint64_t kMissedBound = 10;

TEST(DaemonLoadE2e, TwoHundredConcurrentClientsAgainstTheRealDaemon) {
  ::unsetenv("NOTIFY_SOCKET");
  ae::test::TempDir dir;
  const int sim_port = ae::test::free_tcp_port();
  const int api_port = ae::test::free_tcp_port();
  ASSERT_TRUE(sim_port > 0 && api_port > 0);
  const auto log = dir / "knee.jsonl";
  Child sim{td::modbus_sim_argv(sim_port, log), {}, dir / "sim.err"};
  ASSERT_TRUE(ae::test::wait_for_port(sim_port)) << sim.err();
  std::string text = std::regex_replace(td::rgb_show(td::modbus_address(sim_port), 400, 50),
                                        std::regex("127\\.0\\.0\\.1:0"), "127.0.0.1:" + std::to_string(api_port));
  text += "\n[[station]]\nname = \"hand\"\nlights = [ { address = \"sim:hand\" } ]\nprogram = \"rgb\"\n";
  const auto show = dir / "show.toml";
  td::write_file(show, text);
  Child d{{ae::test::executable("edutainerd").string(), "--config", show.string(), "--devices-dir",
           ae::test::source_path("configs/devices").string()},
          {},
          dir / "d.err"};
  ASSERT_TRUE(ae::test::wait_for_port(api_port)) << d.err();
  httplib::Client probe("127.0.0.1", api_port);
  probe.set_read_timeout(5, 0);
  const auto state = [&] {
    auto r = probe.Get("/api/v1/state");
    return r && r->status == 200 ? nlohmann::json::parse(r->body, nullptr, false) : nlohmann::json{};
  };
  ASSERT_TRUE(td::eventually(
      [&] {
        const auto s = state();
        return s.contains("stations") && s["stations"][0]["devices"][0]["health"] == "ok";
      },
      5s))
      << d.err();
  const auto before = state()["frames"];
  ASSERT_TRUE(before.contains("missed")) << before.dump();

  std::atomic<int> ok{0}, refused{0}, invalid{0};
  std::atomic<bool> go{false};
  std::vector<std::thread> clients;
  for (int i = 0; i < kClients; ++i) {
    clients.emplace_back([&, i] {
      // The clients yield to the daemon as remote ones would (they share its 2 cores here).
      (void)::setpriority(PRIO_PROCESS, static_cast<id_t>(::syscall(SYS_gettid)), 10);
      httplib::Client c("127.0.0.1", api_port);
      c.set_keep_alive(true);
      c.set_connection_timeout(10);
      c.set_read_timeout(15);
      while (!go) std::this_thread::yield();
      for (int k = 0; k < kRequests; ++k) {
        const auto ask = [&]() -> httplib::Result {
          switch ((i + k) % 4) {
            case 0: return c.Get("/api/v1/state");
            case 1:
              return c.Post("/api/v1/stations/knee/reveal", R"({"light": "green", "hold_ms": 60000})",
                            "application/json");
            case 2: return c.Post("/api/v1/stations/hand/cycle", "{}", "application/json");
            default: return c.Get("/");
          }
        };
        auto r = ask();
        if (!r) {
          ++invalid;
          continue;
        }
        if (r->status == 503 || r->status == 429) {
          ++refused;
        } else if (r->status == 200 && (r->get_header_value("Content-Type").starts_with("text/html") ||
                                        !nlohmann::json::parse(r->body, nullptr, false).is_discarded())) {
          ++ok;
        } else {
          ++invalid;
        }
      }
    });
  }
  const auto t0 = std::chrono::steady_clock::now();
  go = true;
  for (auto& t : clients) t.join();
  const auto took = std::chrono::steady_clock::now() - t0;

  EXPECT_EQ(invalid.load(), 0) << "answers that were neither valid nor a clear 503/429";
  EXPECT_EQ(ok.load() + refused.load(), kClients * kRequests);
  EXPECT_LT(took, 20s) << "the burst took " << std::chrono::duration<double>(took).count() << " s";
  std::cout << "[ burst   ] " << ok.load() << " answered, " << refused.load() << " refused (503/429) in "
            << std::chrono::duration<double>(took).count() << " s\n";

  // Afterwards: served on a fresh connection; the frame loop kept its grid; the command reached the device.
  httplib::Client after("127.0.0.1", api_port);
  after.set_read_timeout(5, 0);
  auto r = after.Get("/api/v1/state");
  ASSERT_TRUE(r) << d.err();
  ASSERT_EQ(r->status, 200);
  const auto s = nlohmann::json::parse(r->body);
  const auto missed = s["frames"]["missed"].get<std::uint64_t>() - before["missed"].get<std::uint64_t>();
  const auto frames = s["frames"]["count"].get<std::uint64_t>() - before["count"].get<std::uint64_t>();
  std::cout << "[ frames  ] " << frames << " frames, " << missed << " missed, latest wake-up "
            << s["frames"]["late_max_ms"].get<double>() << " ms late\n";
  EXPECT_LE(missed, kMissedBound) << s["frames"].dump();
  EXPECT_GE(frames, 10U) << "the frame loop ran during the burst";
  EXPECT_EQ(s["stations"][0]["light"], "green") << r->body;
  EXPECT_EQ(s["stations"][0]["devices"][0]["health"], "ok") << r->body;
  EXPECT_TRUE(td::eventually(
      [&] {
        const auto lines = td::read_light_log(log);
        return !lines.empty() && lines.back().g == 1.0 && lines.back().r + lines.back().b == 0.0;
      },
      3s))
      << "the knee's unit shows green: " << ae::test::read_text(log);
  EXPECT_TRUE(d.running());
  ::kill(d.pid(), SIGTERM);
  EXPECT_EQ(d.wait(10s), 0) << d.err();
}

}  // namespace
