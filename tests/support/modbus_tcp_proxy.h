// SPDX-License-Identifier: GPL-2.0-or-later
// A Modbus TCP proxy on loopback in front of a real (emulated) unit that can break the unit's
// answers on demand: for tests of a device answering garbage. Each request a client sends is
// passed on unchanged (so the unit keeps its state and its light log); the unit's answer is
// handed to the current mangle, whose bytes the client gets instead (empty: silence).
#pragma once

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <cstdint>
#include <list>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "tests/support/net.h"

namespace ae::test {

/// How the proxy breaks the unit's answers.
enum class ModbusGarbage {
  none,                  // passed on as the unit sent them
  wrong_function,        // another (real) function code than the request's
  wrong_length,          // a byte count or quantity that does not match the request
  exception,             // exception 04 (server device failure) instead of the answer
  truncated,             // the first half of the answer, then nothing
  garbage_then_silence,  // 12 bytes of noise for the first request on a connection, then nothing
};

inline const char* to_string(ModbusGarbage g) {
  switch (g) {
    case ModbusGarbage::none: return "none";
    case ModbusGarbage::wrong_function: return "wrong_function";
    case ModbusGarbage::wrong_length: return "wrong_length";
    case ModbusGarbage::exception: return "exception";
    case ModbusGarbage::truncated: return "truncated";
    case ModbusGarbage::garbage_then_silence: return "garbage_then_silence";
  }
  return "?";
}

/// What the client gets for the unit's `reply` (a whole MBAP frame: 7 header bytes, the
/// function code at [7]); `nth` counts the replies on this connection from 0. Pure.
inline std::vector<std::uint8_t> mangle_modbus_reply(ModbusGarbage g, std::vector<std::uint8_t> reply, int nth) {
  if (reply.size() < 8) return reply;
  const auto set_length = [&reply] {  // the MBAP length: unit id + PDU
    const std::size_t n = reply.size() - 6;
    reply[4] = static_cast<std::uint8_t>(n >> 8);
    reply[5] = static_cast<std::uint8_t>(n & 0xff);
  };
  const std::uint8_t fc = reply[7];
  switch (g) {
    case ModbusGarbage::none: return reply;
    case ModbusGarbage::wrong_function:
      reply[7] = fc == 0x10 ? 0x0f : fc == 0x04 ? 0x03 : fc == 0x03 ? 0x04 : 0x10;
      return reply;
    case ModbusGarbage::wrong_length:
      if ((fc == 0x03 || fc == 0x04) && reply.size() >= 11 && reply[8] >= 2) {
        reply[8] = static_cast<std::uint8_t>(reply[8] - 2);  // one register short, consistently framed
        reply.resize(reply.size() - 2);
      } else if ((fc == 0x0f || fc == 0x10) && reply.size() >= 12) {
        reply[11] = static_cast<std::uint8_t>(reply[11] + 1);  // confirms one register more than asked
      } else {
        reply.push_back(0xa5);  // two bytes the function does not have
        reply.push_back(0x5a);
      }
      set_length();
      return reply;
    case ModbusGarbage::exception:
      reply.resize(9);
      reply[7] = static_cast<std::uint8_t>(fc | 0x80);
      reply[8] = 0x04;
      set_length();
      return reply;
    case ModbusGarbage::truncated: reply.resize(reply.size() / 2); return reply;
    case ModbusGarbage::garbage_then_silence:
      if (nth == 0) return {0xde, 0xad, 0xbe, 0xef, 0x00, 0x01, 0x02, 0x03, 0xff, 0xfe, 0xfd, 0xfc};
      return {};
  }
  return reply;
}

class ModbusTcpProxy {
 public:
  /// Listens on 127.0.0.1 (a port the kernel picks: port()) and connects each client to
  /// 127.0.0.1:`upstream_port`.
  explicit ModbusTcpProxy(int upstream_port) : upstream_port_{upstream_port} {
    listen_fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
    int one = 1;
    ::setsockopt(listen_fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
    sockaddr_in a = detail::loopback(0);
    socklen_t len = sizeof a;
    if (::bind(listen_fd_, detail::as_sockaddr(a), sizeof a) == 0 &&
        ::getsockname(listen_fd_, detail::as_sockaddr(a), &len) == 0 && ::listen(listen_fd_, 8) == 0)
      port_ = ntohs(a.sin_port);
    accept_thread_ = std::thread([this] { accept_loop(); });
  }
  ~ModbusTcpProxy() {
    stop_ = true;
    ::shutdown(listen_fd_, SHUT_RDWR);
    accept_thread_.join();
    ::close(listen_fd_);
    std::lock_guard lock(mutex_);
    for (auto& t : connections_) t.join();
  }
  ModbusTcpProxy(const ModbusTcpProxy&) = delete;
  ModbusTcpProxy& operator=(const ModbusTcpProxy&) = delete;

  /// The proxy's port (0 when it could not listen).
  [[nodiscard]] int port() const { return port_; }
  /// From now on, every answer is broken this way (none: passed on).
  void set(ModbusGarbage g) { mode_ = g; }
  /// Answers the unit sent while a mangle was set (what the clients got broken).
  [[nodiscard]] int mangled() const { return mangled_; }
  /// Connections accepted so far (a client that reconnects counts again).
  [[nodiscard]] int accepted() const { return accepted_; }

 private:
  /// Read exactly n bytes (false on close, error, or stop).
  bool read_exact(int fd, std::uint8_t* out, std::size_t n) {
    std::size_t got = 0;
    while (got < n) {
      if (stop_) return false;
      pollfd p{fd, POLLIN, 0};
      const int ready = ::poll(&p, 1, 100);
      if (ready == 0) continue;
      if (ready < 0) return false;
      const ssize_t r = ::recv(fd, out + got, n - got, 0);
      if (r <= 0) return false;
      got += static_cast<std::size_t>(r);
    }
    return true;
  }
  /// One MBAP frame (header + PDU), or nullopt when the peer went away.
  std::optional<std::vector<std::uint8_t>> read_frame(int fd) {
    std::vector<std::uint8_t> frame(6);
    if (!read_exact(fd, frame.data(), 6)) return std::nullopt;
    const std::size_t length = (std::size_t(frame[4]) << 8) | frame[5];
    if (length == 0 || length > 260) return std::nullopt;
    frame.resize(6 + length);
    if (!read_exact(fd, frame.data() + 6, length)) return std::nullopt;
    return frame;
  }

  void accept_loop() {
    while (!stop_) {
      const int client = ::accept4(listen_fd_, nullptr, nullptr, SOCK_CLOEXEC);
      if (client < 0) return;
      ++accepted_;
      std::lock_guard lock(mutex_);
      connections_.emplace_back([this, client] { serve(client); });
    }
  }

  void serve(int client) {
    const int upstream = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
    sockaddr_in a = detail::loopback(upstream_port_);
    if (upstream >= 0 && ::connect(upstream, detail::as_sockaddr(a), sizeof a) == 0) {
      for (int nth = 0; !stop_; ++nth) {
        const auto request = read_frame(client);
        if (!request) break;
        if (::send(upstream, request->data(), request->size(), MSG_NOSIGNAL) < 0) break;
        auto reply = read_frame(upstream);
        if (!reply) break;
        const ModbusGarbage g = mode_;
        if (g != ModbusGarbage::none) ++mangled_;
        const auto out = mangle_modbus_reply(g, std::move(*reply), nth);
        if (!out.empty() && ::send(client, out.data(), out.size(), MSG_NOSIGNAL) < 0) break;
      }
    }
    if (upstream >= 0) ::close(upstream);
    ::close(client);
  }

  int upstream_port_;
  int listen_fd_ = -1;
  int port_ = 0;
  std::atomic<ModbusGarbage> mode_{ModbusGarbage::none};
  std::atomic<bool> stop_{false};
  std::atomic<int> mangled_{0};
  std::atomic<int> accepted_{0};
  std::thread accept_thread_;
  std::mutex mutex_;
  std::list<std::thread> connections_;
};

}  // namespace ae::test
