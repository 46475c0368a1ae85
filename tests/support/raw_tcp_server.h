// SPDX-License-Identifier: GPL-2.0-or-later
// A raw TCP server thread on loopback that answers each request with bytes the test chooses:
// for protocol tests that need a misbehaving peer (silence, garbage, a closed connection).
#pragma once

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <cstdint>
#include <functional>
#include <thread>
#include <vector>

namespace ae::test {

/// A raw TCP server on loopback: for each request read, `reply` returns the bytes to send back
/// (empty = stay silent); `close_after` closes the connection after replying.
class RawServer {
 public:
  using Reply = std::function<std::vector<std::uint8_t>(const std::vector<std::uint8_t>& request)>;
  RawServer(Reply reply, bool close_after) : reply_{std::move(reply)}, close_after_{close_after} {
    listen_fd_ = ::socket(AF_INET, SOCK_STREAM, 0);
    int one = 1;
    ::setsockopt(listen_fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    (void)::bind(listen_fd_, reinterpret_cast<sockaddr*>(&a), sizeof a);
    socklen_t len = sizeof a;
    (void)::getsockname(listen_fd_, reinterpret_cast<sockaddr*>(&a), &len);
    port_ = ntohs(a.sin_port);
    (void)::listen(listen_fd_, 4);
    thread_ = std::thread([this] { run(); });
  }
  ~RawServer() {
    stop_ = true;
    ::shutdown(listen_fd_, SHUT_RDWR);
    ::close(listen_fd_);
    thread_.join();
  }
  [[nodiscard]] int port() const { return port_; }

 private:
  void run() {
    while (!stop_) {
      const int fd = ::accept(listen_fd_, nullptr, nullptr);
      if (fd < 0) return;
      timeval tv{0, 100000};
      ::setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
      while (!stop_) {
        std::uint8_t buf[300];
        const ssize_t n = ::recv(fd, buf, sizeof buf, 0);
        if (n == 0) break;
        if (n < 0) continue;  // timeout: look at stop_ again
        const auto out = reply_(std::vector<std::uint8_t>(buf, buf + n));
        if (!out.empty()) (void)::send(fd, out.data(), out.size(), MSG_NOSIGNAL);
        if (close_after_) break;
      }
      ::close(fd);
    }
  }
  Reply reply_;
  bool close_after_;
  int listen_fd_ = -1;
  int port_ = 0;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace ae::test
