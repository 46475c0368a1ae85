// SPDX-License-Identifier: GPL-2.0-or-later
// The Modbus TCP slave over real sockets on 127.0.0.1 (bounded counts, loopback only): a libmodbus
// master writes and reads; a slow-loris client delays nobody else and its held partial frame is
// dropped after the frame deadline; 200 connections connect and are served quickly; host names
// resolve (localhost:0 reports the address really bound) and what does not resolve is refused;
// non-Modbus MBAP frames are dropped and a broken length closes the connection.
#include <gtest/gtest.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <thread>
#include <vector>

#include <arpa/inet.h>
#include <modbus.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include "sim/devices/modbus_dimmer_emulator.h"
#include "sim/server/modbus_slave.h"

namespace ae::sim {
namespace {

using namespace std::chrono_literals;
using Steady = std::chrono::steady_clock;

/// A slave polled on a thread of its own until the rig goes away.
struct ServedSlave {
  SteadyClock clock;
  ModbusDimmerEmulator dev;
  std::unique_ptr<ModbusSlave> slave;
  std::atomic<bool> stop{false};
  std::thread thread;
  explicit ServedSlave(TcpLimits limits = {}, ModbusDimmerOptions options = {})
      : dev{wirenboard_mrgbw_map(), clock, options} {
    auto s = ModbusSlave::tcp("127.0.0.1", 0, dev, 1, limits);
    EXPECT_TRUE(s.ok()) << (s.ok() ? "" : s.error().message());
    if (!s) return;
    slave = std::move(*s);
    thread = std::thread([this] {
      while (!stop) {
        auto served = slave->poll(5ms);
        EXPECT_TRUE(served.ok()) << (served.ok() ? "" : served.error().message());
        if (!served) return;
      }
    });
  }
  ~ServedSlave() {
    stop = true;
    if (thread.joinable()) thread.join();
  }
  [[nodiscard]] int port() const { return slave ? slave->port() : 0; }
};

/// A raw TCP client on 127.0.0.1.
class Client {
 public:
  explicit Client(int port) : fd_{::socket(AF_INET, SOCK_STREAM, 0)} {
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    a.sin_port = htons(static_cast<std::uint16_t>(port));
    connected_ = ::connect(fd_, static_cast<sockaddr*>(static_cast<void*>(&a)), sizeof a) == 0;
    const int one = 1;
    (void)::setsockopt(fd_, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
  }
  ~Client() { ::close(fd_); }
  Client(const Client&) = delete;
  Client& operator=(const Client&) = delete;
  [[nodiscard]] bool connected() const { return connected_; }
  bool send(const Bytes& b) { return ::send(fd_, b.data(), b.size(), MSG_NOSIGNAL) == static_cast<ssize_t>(b.size()); }
  /// Exactly `n` bytes within `timeout`, or nullopt (timeout, or the server closed: closed() says).
  std::optional<Bytes> receive(std::size_t n, std::chrono::milliseconds timeout) {
    Bytes out;
    const auto end = Steady::now() + timeout;
    while (out.size() < n) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(end - Steady::now());
      if (left.count() <= 0) return std::nullopt;
      pollfd p{fd_, POLLIN, 0};
      if (::poll(&p, 1, static_cast<int>(left.count())) <= 0) continue;
      std::uint8_t buf[512];
      const ssize_t got = ::recv(fd_, buf, std::min(sizeof buf, n - out.size()), 0);
      if (got <= 0) {
        closed_ = true;
        return std::nullopt;
      }
      out.insert(out.end(), buf, buf + got);
    }
    return out;
  }
  /// True once the server closed the connection (within `timeout`).
  bool closed_within(std::chrono::milliseconds timeout) {
    (void)receive(1, timeout);
    return closed_;
  }

 private:
  int fd_;
  bool connected_ = false;
  bool closed_ = false;
};

/// FC03 read of one register at 0, transaction `tid`.
Bytes read_request(std::uint16_t tid, std::uint8_t unit = 1) {
  return Bytes{static_cast<std::uint8_t>(tid >> 8), static_cast<std::uint8_t>(tid), 0x00, 0x00, 0x00, 0x06, unit,
               0x03, 0x00, 0x00, 0x00, 0x01};
}
constexpr std::size_t kReadReply = 11;  // MBAP 7 + fc + count + 2 bytes

TEST(SimsrvSlave, LibmodbusMasterWritesAndReadsOverLoopback) {
  SteadyClock clock;
  ModbusDimmerOptions options;
  options.fade_default = 2;  // 20 ms
  ModbusDimmerEmulator dev{wirenboard_mrgbw_map(), clock, options};
  auto slave = ModbusSlave::tcp("127.0.0.1", 0, dev, 1);
  ASSERT_TRUE(slave.ok()) << slave.error().message();
  const int port = (*slave)->port();
  ASSERT_GT(port, 0);
  std::atomic<bool> done{false};
  std::thread master([&] {
    modbus_t* ctx = modbus_new_tcp("127.0.0.1", port);
    ASSERT_NE(ctx, nullptr);
    modbus_set_response_timeout(ctx, 2, 0);
    ASSERT_EQ(modbus_connect(ctx), 0);
    const std::uint16_t grb[3] = {10, 20, 30};
    EXPECT_EQ(modbus_write_registers(ctx, 0, 3, grb), 3);
    std::uint16_t back[3] = {};
    EXPECT_EQ(modbus_read_registers(ctx, 0, 3, back), 3);
    EXPECT_EQ(back[0], 10);
    EXPECT_EQ(back[2], 30);
    EXPECT_EQ(modbus_write_register(ctx, 13, 1), -1);  // fade min is 2: exception
    EXPECT_EQ(errno, EMBXILVAL);
    EXPECT_EQ(modbus_read_registers(ctx, 50, 1, back), -1);
    EXPECT_EQ(errno, EMBXILADD);
    std::uint16_t sig[6] = {};
    EXPECT_EQ(modbus_read_input_registers(ctx, 200, 6, sig), 6);
    EXPECT_EQ(sig[0], 'W');
    modbus_close(ctx);
    modbus_free(ctx);
    done = true;
  });
  const auto deadline = Steady::now() + 10s;
  while (!done && Steady::now() < deadline) {
    auto served = (*slave)->poll(20ms);
    ASSERT_TRUE(served.ok()) << served.error().message();
  }
  master.join();
  EXPECT_TRUE(done);
  EXPECT_EQ(dev.holding(1), 20);
  EXPECT_EQ((*slave)->exceptions(), 2);
  std::this_thread::sleep_for(30ms);  // past the 20 ms fade
  EXPECT_NEAR(dev.light_at(clock.now()).r, 20 / 255.0, 1e-9);
}

TEST(SimsrvSlave, ASlowLorisClientDelaysNobodyElse) {
  ServedSlave rig;
  ASSERT_GT(rig.port(), 0);
  Client loris{rig.port()};
  ASSERT_TRUE(loris.connected());
  const Bytes held = read_request(7);
  ASSERT_TRUE(loris.send(Bytes(held.begin(), held.begin() + 3)));  // a partial frame, held
  std::this_thread::sleep_for(20ms);
  Client other{rig.port()};
  ASSERT_TRUE(other.connected());
  for (int i = 0; i < 5; ++i) {
    ASSERT_TRUE(loris.send(Bytes{held[static_cast<std::size_t>(3 + i)]}));  // one byte now and then
    const auto start = Steady::now();
    ASSERT_TRUE(other.send(read_request(static_cast<std::uint16_t>(100 + i))));
    const auto reply = other.receive(kReadReply, 2s);
    const auto took = Steady::now() - start;
    ASSERT_TRUE(reply.has_value()) << "request " << i;
    EXPECT_EQ((*reply)[1], 100 + i);
    // libmodbus' blocking receive held everyone for its 500 ms byte timeout; a poll loop answers
    // at once (generous bound: two cores shared by parallel builds).
    EXPECT_LT(took, 100ms) << "request " << i;
    std::this_thread::sleep_for(40ms);
  }
  // The loris finishes its frame and is answered too.
  ASSERT_TRUE(loris.send(Bytes(held.begin() + 8, held.end())));
  const auto reply = loris.receive(kReadReply, 2s);
  ASSERT_TRUE(reply.has_value());
  EXPECT_EQ((*reply)[1], 7);
}

TEST(SimsrvSlave, AHeldPartialFrameIsDroppedAfterTheFrameDeadline) {
  TcpLimits limits;
  limits.frame_timeout = 150ms;
  ServedSlave rig{limits};
  Client loris{rig.port()};
  ASSERT_TRUE(loris.send(Bytes{0x00, 0x01, 0x00}));
  const auto start = Steady::now();
  EXPECT_TRUE(loris.closed_within(3s));
  EXPECT_GE(Steady::now() - start, 100ms);
  Client fine{rig.port()};
  ASSERT_TRUE(fine.send(read_request(1)));
  EXPECT_TRUE(fine.receive(kReadReply, 2s).has_value());
}

TEST(SimsrvSlave, TwoHundredConnectionsConnectAndAreServedQuickly) {
  ServedSlave rig;
  const auto start = Steady::now();
  std::vector<std::unique_ptr<Client>> clients;
  for (int i = 0; i < 200; ++i) {
    clients.push_back(std::make_unique<Client>(rig.port()));
    ASSERT_TRUE(clients.back()->connected()) << i;
  }
  for (std::size_t i = 0; i < clients.size(); ++i) ASSERT_TRUE(clients[i]->send(read_request(static_cast<std::uint16_t>(i))));
  for (std::size_t i = 0; i < clients.size(); ++i) {
    const auto reply = clients[i]->receive(kReadReply, 3s);
    ASSERT_TRUE(reply.has_value()) << i;
    EXPECT_EQ((*reply)[1], static_cast<std::uint8_t>(i));
  }
  // A backlog of 8 made this take 10 s (SYN retries); now well under one.
  EXPECT_LT(Steady::now() - start, 3s);
}

TEST(SimsrvSlave, HostNamesResolveAndTheBoundAddressIsReported) {
  SteadyClock clock;
  ModbusDimmerEmulator dev{wirenboard_mrgbw_map(), clock, {}};
  auto s = ModbusSlave::tcp("localhost", 0, dev, 1);
  ASSERT_TRUE(s.ok()) << s.error().message();
  const std::string address = (*s)->address();
  EXPECT_EQ(address.find("255.255.255.255"), std::string::npos) << address;
  EXPECT_TRUE(address.rfind("127.0.0.1:", 0) == 0 || address.rfind("[::1]:", 0) == 0) << address;
  EXPECT_GT((*s)->port(), 0);
  EXPECT_NE(address.find(":" + std::to_string((*s)->port())), std::string::npos) << address;

  auto numeric = ModbusSlave::tcp("127.0.0.1", 0, dev, 1);
  ASSERT_TRUE(numeric.ok());
  EXPECT_EQ((*numeric)->address(), "127.0.0.1:" + std::to_string((*numeric)->port()));
}

TEST(SimsrvSlave, AHostThatDoesNotResolveIsRefused) {
  SteadyClock clock;
  ModbusDimmerEmulator dev{wirenboard_mrgbw_map(), clock, {}};
  for (const char* host : {"no-such-host.invalid", "256.1.1.1", ""}) {
    auto s = ModbusSlave::tcp(host, 0, dev, 1);
    ASSERT_FALSE(s.ok()) << host;
    EXPECT_EQ(s.error().kind(), ErrorKind::invalid_input) << host;
    EXPECT_NE(s.error().message().find("failed to"), std::string::npos) << s.error().message();
  }
}

TEST(SimsrvSlave, NonModbusFramesAreDroppedAndABrokenLengthClosesTheConnection) {
  ServedSlave rig;
  Client c{rig.port()};
  Bytes other = read_request(9);
  other[3] = 0x01;  // protocol id 1
  ASSERT_TRUE(c.send(other));
  ASSERT_TRUE(c.send(read_request(10)));
  const auto reply = c.receive(kReadReply, 2s);
  ASSERT_TRUE(reply.has_value());
  EXPECT_EQ((*reply)[1], 10);  // the first reply is the Modbus frame's: protocol 1 got none
  EXPECT_EQ((*reply)[2], 0);
  EXPECT_EQ((*reply)[3], 0);

  // Function 0x83 (an exception code, not a request): exception 1, function byte 0x83.
  Bytes fc83 = read_request(11);
  fc83[7] = 0x83;
  ASSERT_TRUE(c.send(fc83));
  const auto ex = c.receive(9, 2s);
  ASSERT_TRUE(ex.has_value());
  EXPECT_EQ((*ex)[5], 3);  // length: unit + 2
  EXPECT_EQ((*ex)[7], 0x83);
  EXPECT_EQ((*ex)[8], 0x01);

  Bytes broken = read_request(12);
  broken[5] = 0x01;  // length 1: a unit id and no function code
  ASSERT_TRUE(c.send(broken));
  EXPECT_TRUE(c.closed_within(2s));
}

}  // namespace
}  // namespace ae::sim
