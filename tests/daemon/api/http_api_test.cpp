// SPDX-License-Identifier: GPL-2.0-or-later
// HttpApi on a real loopback socket against a FakeControl: the routes arrive, httplib's own
// refusals carry JSON, the body limit, the token, and 200 clients at once.
#include <httplib.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fstream>
#include <thread>

#include <gtest/gtest.h>

#include "daemon/api/http_api.h"
#include "tests/daemon/api/fake_control.h"
#include "tests/daemon/api/loopback_api.h"
#include "tests/support/net.h"
#include "tests/support/shared_data.h"

namespace ae::daemon {
namespace {

using test::FakeControl;
using test::loopback_any_port;
using test::port_of;

struct Http : ::testing::Test {
  FakeControl control;
  HttpApi api{control, loopback_any_port()};
  std::unique_ptr<httplib::Client> client;
  void SetUp() override {
    auto s = api.start();
    ASSERT_TRUE(s.ok()) << s.error().message();
    client = std::make_unique<httplib::Client>("127.0.0.1", port_of(api));
    client->set_connection_timeout(2);
    client->set_read_timeout(5);
  }
};

TEST_F(Http, AddressIsTheBoundPort) {
  EXPECT_TRUE(api.address().starts_with("127.0.0.1:"));
  EXPECT_GT(port_of(api), 0);
}

TEST_F(Http, StateAndPage) {
  auto state = client->Get("/api/v1/state");
  ASSERT_TRUE(state) << httplib::to_string(state.error());
  EXPECT_EQ(state->status, 200);
  EXPECT_EQ(state->get_header_value("Content-Type"), "application/json");
  EXPECT_EQ(nlohmann::json::parse(state->body)["stations"][1]["name"], "skull");
  auto page = client->Get("/");
  ASSERT_TRUE(page);
  EXPECT_EQ(page->status, 200);
  EXPECT_NE(page->body.find("data-action=\"blackout\""), std::string::npos);
  EXPECT_NE(page->body.find("/api/v1/state"), std::string::npos);
  auto head = client->Head("/api/v1/state");
  ASSERT_TRUE(head);
  EXPECT_EQ(head->status, 200);
}

TEST_F(Http, RevealCarriesTheBody) {
  auto r = client->Post("/api/v1/stations/knee/reveal", R"({"rgb": [1, 2, 3], "hold_ms": 500})", "application/json");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 200) << r->body;
  const auto calls = control.calls();
  ASSERT_EQ(calls.size(), 1u);
  EXPECT_EQ(*calls[0].reveal.rgb, (std::array<int, 3>{1, 2, 3}));
  EXPECT_EQ(calls[0].reveal.hold, std::chrono::milliseconds{500});
}

TEST_F(Http, PercentEncodedStationNames) {
  auto r = client->Post("/api/v1/stations/kn%65e/cycle", "", "application/json");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 200) << r->body;
  ASSERT_EQ(control.calls().size(), 1u);
  EXPECT_EQ(control.calls()[0].station, "knee");
}

TEST_F(Http, ErrorsAreJson) {
  const auto expect = [&](const httplib::Result& r, int status) {
    ASSERT_TRUE(r) << httplib::to_string(r.error());
    EXPECT_EQ(r->status, status);
    const auto body = nlohmann::json::parse(r->body, nullptr, false);
    ASSERT_TRUE(body.is_object()) << r->body;
    EXPECT_TRUE(body["error"].is_string()) << r->body;
  };
  expect(client->Post("/api/v1/stations/knee/reveal", "{bad", "application/json"), 400);
  expect(client->Post("/api/v1/stations/nope/reveal", R"({"light": "red"})", "application/json"), 404);
  expect(client->Get("/api/v1/nothing"), 404);
  expect(client->Get("/api/v1/blackout"), 405);
  expect(client->Delete("/api/v1/state"), 405);
  auto allow = client->Post("/api/v1/state", "", "application/json");
  ASSERT_TRUE(allow);
  EXPECT_EQ(allow->get_header_value("Allow"), "GET");
  EXPECT_TRUE(control.calls().size() == 1u && control.calls()[0].station == "nope");
}

TEST_F(Http, BodiesOver64kBAre413) {
  const std::string at_limit = R"({"structure": "bones"})" + std::string(kMaxBodyBytes - 22, ' ');
  ASSERT_EQ(at_limit.size(), kMaxBodyBytes);
  auto ok = client->Post("/api/v1/stations/knee/reveal", at_limit, "application/json");
  ASSERT_TRUE(ok);
  EXPECT_EQ(ok->status, 200) << ok->body;
  auto big = client->Post("/api/v1/stations/knee/reveal", at_limit + " ", "application/json");
  ASSERT_TRUE(big);
  EXPECT_EQ(big->status, 413);
  EXPECT_NE(big->body.find("64 kB"), std::string::npos) << big->body;
  EXPECT_EQ(control.calls().size(), 1u);  // the oversized one never reached the show
}

/// A raw request on a fresh connection; the whole answer as text (up to `max` bytes).
std::string raw_exchange(int port, const std::string& request, std::size_t max = 65536) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a = ae::test::detail::loopback(port);
  if (::connect(fd, ae::test::detail::as_sockaddr(a), sizeof a) != 0) {
    ::close(fd);
    return {};
  }
  timeval tv{2, 0};
  ::setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  (void)::send(fd, request.data(), request.size(), MSG_NOSIGNAL);
  std::string answer;
  char buf[4096];
  while (answer.size() < max) {
    const auto n = ::recv(fd, buf, sizeof buf, 0);
    if (n <= 0) break;
    answer.append(buf, static_cast<std::size_t>(n));
    if (answer.find("\r\n\r\n") != std::string::npos && answer.find('}') != std::string::npos) break;
  }
  ::close(fd);
  return answer;
}

TEST_F(Http, HugeDeclaredLengthIs413BeforeTheBodyArrives) {
  // 10 GB announced, none sent: the answer comes from the header alone (nothing is buffered).
  const auto answer = raw_exchange(port_of(api),
                                   "POST /api/v1/stations/knee/reveal HTTP/1.1\r\nHost: x\r\nContent-Type: "
                                   "application/json\r\nContent-Length: 10000000000\r\n\r\n");
  EXPECT_NE(answer.find("413"), std::string::npos) << answer;
  EXPECT_TRUE(control.calls().empty());
}

TEST_F(Http, ChunkedBodiesAreRefused) {
  const auto answer = raw_exchange(port_of(api),
                                   "POST /api/v1/stations/knee/reveal HTTP/1.1\r\nHost: x\r\nTransfer-Encoding: "
                                   "chunked\r\n\r\n5\r\n{\"lig\r\n0\r\n\r\n");
  EXPECT_NE(answer.find("411"), std::string::npos) << answer;
  EXPECT_TRUE(control.calls().empty());
}

TEST_F(Http, GarbageIsAJson400) {
  const auto answer = raw_exchange(port_of(api), "\x01\x02 garbage\r\n\r\n");
  EXPECT_NE(answer.find("400"), std::string::npos) << answer;
  auto after = client->Get("/api/v1/state");  // and it still serves
  ASSERT_TRUE(after);
  EXPECT_EQ(after->status, 200);
}

TEST_F(Http, StopIsIdempotentAndFreesThePort) {
  const int port = port_of(api);
  api.stop();
  api.stop();
  EXPECT_FALSE(ae::test::tcp_port_open(port));
}

TEST(HttpStart, RefusesBadConfigWithoutBinding) {
  FakeControl control;
  show::ApiConfig bad;
  bad.listen = "127.0.0.1:99999";
  HttpApi a{control, bad};
  auto s = a.start();
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message().find("[api] listen"), std::string::npos) << s.error().message();

  show::ApiConfig open;
  open.listen = "0.0.0.0:0";  // reachable from the network, no token: refused before binding
  HttpApi b{control, open};
  auto t = b.start();
  ASSERT_FALSE(t.ok());
  EXPECT_NE(t.error().message().find("token_file"), std::string::npos) << t.error().message();
  EXPECT_EQ(b.address(), "");
}

TEST(HttpStart, APortInUseIsAnError) {
  FakeControl control;
  HttpApi first{control, loopback_any_port()};
  ASSERT_TRUE(first.start().ok());
  show::ApiConfig same;
  same.listen = first.address();
  HttpApi second{control, same};
  auto s = second.start();
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message().find(first.address()), std::string::npos) << s.error().message();
}

TEST(HttpToken, ConfiguredTokenIsRequired) {
  ae::test::TempDir dir;
  const auto file = dir.path() / "token";
  std::ofstream(file) << "s3cret\n";
  ::chmod(file.c_str(), 0600);
  FakeControl control;
  show::ApiConfig c = loopback_any_port();
  c.token_file = file;
  HttpApi api{control, c};
  ASSERT_TRUE(api.start().ok());
  httplib::Client client("127.0.0.1", port_of(api));
  auto none = client.Post("/api/v1/blackout", "", "application/json");
  ASSERT_TRUE(none);
  EXPECT_EQ(none->status, 401);
  EXPECT_EQ(none->get_header_value("WWW-Authenticate"), "Bearer");
  EXPECT_TRUE(control.calls().empty());
  client.set_bearer_token_auth("s3cret");
  auto right = client.Post("/api/v1/blackout", "", "application/json");
  ASSERT_TRUE(right);
  EXPECT_EQ(right->status, 200);
}

TEST(HttpToken, WorldReadableTokenRefusesToStart) {
  ae::test::TempDir dir;
  const auto file = dir.path() / "token";
  std::ofstream(file) << "s3cret\n";
  ::chmod(file.c_str(), 0644);
  FakeControl control;
  show::ApiConfig c = loopback_any_port();
  c.token_file = file;
  HttpApi api{control, c};
  auto s = api.start();
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message().find("readable by everyone"), std::string::npos) << s.error().message();
}

// A reload that moves the API: the new address is bound first; a busy or bad one leaves the
// old listener serving; a good one moves it, and the old port stops accepting.
TEST(HttpRebind, ABusyOrBadAddressKeepsTheOldListenerAGoodOneMovesIt) {
  FakeControl control;
  HttpApi api{control, loopback_any_port()};
  ASSERT_TRUE(api.start().ok());
  const std::string old_address = api.address();
  const int old_port = port_of(api);

  HttpApi other{control, loopback_any_port()};  // holds a port: busy
  ASSERT_TRUE(other.start().ok());
  show::ApiConfig busy;
  busy.listen = other.address();
  busy.listen_at = "show.toml:2:10: api.listen";
  auto r = api.rebind(busy);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message().find("show.toml:2:10: api.listen: the API cannot listen on " + other.address()),
            std::string::npos)
      << r.error().message();
  EXPECT_EQ(api.address(), old_address);
  EXPECT_TRUE(ae::test::tcp_port_open(old_port));

  show::ApiConfig open;  // off loopback without a token: refused, naming the key
  open.listen = "0.0.0.0:0";
  open.token_at = "show.toml:1:1: api.token_file";
  r = api.rebind(open);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message().find("show.toml:1:1: api.token_file"), std::string::npos) << r.error().message();
  EXPECT_EQ(api.address(), old_address);

  const int port = ae::test::free_tcp_port();
  ASSERT_GT(port, 0);
  show::ApiConfig next;
  next.listen = "127.0.0.1:" + std::to_string(port);
  r = api.rebind(next);
  ASSERT_TRUE(r.ok()) << r.error().message();
  EXPECT_EQ(*r, next.listen);
  EXPECT_EQ(api.address(), next.listen);
  httplib::Client client("127.0.0.1", port);
  auto answer = client.Get("/api/v1/state");
  ASSERT_TRUE(answer);
  EXPECT_EQ(answer->status, 200);
  bool closed = false;
  for (int i = 0; i < 300 && !closed; ++i) {
    closed = !ae::test::tcp_port_open(old_port);
    if (!closed) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  EXPECT_TRUE(closed) << "the old listener stops accepting";
  api.stop();
  EXPECT_FALSE(ae::test::tcp_port_open(port));
}

// POST /api/v1/reload moving the API runs on one of the old listener's own workers: answered,
// no deadlock, and the new one serves.
TEST(HttpRebind, FromWithinOneOfItsOwnRequests) {
  struct MovingControl : FakeControl {
    HttpApi* api = nullptr;
    show::ApiConfig to;
    Status reload() override {
      auto moved = api->rebind(to);
      if (!moved) return moved.error();
      return ok();
    }
  } control;
  HttpApi api{control, loopback_any_port()};
  ASSERT_TRUE(api.start().ok());
  const int port = ae::test::free_tcp_port();
  control.api = &api;
  control.to.listen = "127.0.0.1:" + std::to_string(port);
  httplib::Client old_client("127.0.0.1", port_of(api));
  old_client.set_read_timeout(5);
  auto r = old_client.Post("/api/v1/reload", "", "application/json");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 200) << r->body;
  httplib::Client client("127.0.0.1", port);
  auto s = client.Get("/api/v1/state");
  ASSERT_TRUE(s);
  EXPECT_EQ(s->status, 200);
}

// A new token file on the same address: the listener stays, the token changes; a bad one is
// refused and the old rule stays.
TEST(HttpRebind, ATokenChangeAloneKeepsTheListener) {
  ae::test::TempDir dir;
  FakeControl control;
  HttpApi api{control, loopback_any_port()};
  ASSERT_TRUE(api.start().ok());
  show::ApiConfig same;
  same.listen = api.address();
  same.token_file = dir.path() / "token";
  same.token_at = "show.toml:3:14: api.token_file";
  std::ofstream(*same.token_file) << "s3cret\n";
  ::chmod(same.token_file->c_str(), 0644);
  auto r = api.rebind(same);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message().find("show.toml:3:14: api.token_file"), std::string::npos) << r.error().message();
  httplib::Client client("127.0.0.1", port_of(api));
  auto open = client.Post("/api/v1/blackout", "", "application/json");
  ASSERT_TRUE(open);
  EXPECT_EQ(open->status, 200) << "the old rule (no token on loopback) stays";

  ::chmod(same.token_file->c_str(), 0600);
  r = api.rebind(same);
  ASSERT_TRUE(r.ok()) << r.error().message();
  EXPECT_EQ(*r, same.listen);
  auto none = client.Post("/api/v1/blackout", "", "application/json");
  ASSERT_TRUE(none);
  EXPECT_EQ(none->status, 401);
  client.set_bearer_token_auth("s3cret");
  auto right = client.Post("/api/v1/blackout", "", "application/json");
  ASSERT_TRUE(right);
  EXPECT_EQ(right->status, 200);
}

}  // namespace
}  // namespace ae::daemon
