// SPDX-License-Identifier: GPL-2.0-or-later
// HttpApi under load on loopback: 200 clients at once against a FakeControl (label slow: some
// 1000 requests and 200 threads, about a second here, longer under sanitizers).
#include <httplib.h>

#include <atomic>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "daemon/api/http_api.h"
#include "tests/daemon/api/fake_control.h"
#include "tests/daemon/api/loopback_api.h"

namespace ae::daemon {
namespace {

using test::FakeControl;
using test::loopback_any_port;
using test::port_of;

// 200 clients at once, each with its own keep-alive connection doing state reads and reveals,
// against 16 workers: every request is answered, none lost, nothing crashes.
TEST(HttpLoad, TwoHundredConcurrentClients) {
  FakeControl control;
  HttpApi api{control, loopback_any_port()};
  ASSERT_TRUE(api.start().ok());
  const int port = port_of(api);
  constexpr int kClients = 200, kRequests = 5;
  std::atomic<int> answered{0}, failed{0};
  std::vector<std::thread> clients;
  for (int i = 0; i < kClients; ++i) {
    clients.emplace_back([&, i] {
      httplib::Client c("127.0.0.1", port);
      c.set_keep_alive(true);
      c.set_connection_timeout(10);
      c.set_read_timeout(20);
      for (int k = 0; k < kRequests; ++k) {
        auto r = (i + k) % 2 == 0 ? c.Get("/api/v1/state")
                                  : c.Post("/api/v1/stations/knee/reveal", R"({"light": "green"})", "application/json");
        (r && r->status == 200 ? answered : failed)++;
      }
    });
  }
  for (auto& t : clients) t.join();
  EXPECT_EQ(failed.load(), 0);
  EXPECT_EQ(answered.load(), kClients * kRequests);
  // and one more afterwards, on a fresh connection
  httplib::Client after("127.0.0.1", port);
  auto r = after.Get("/api/v1/state");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 200);
}

}  // namespace
}  // namespace ae::daemon
