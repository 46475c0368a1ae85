// SPDX-License-Identifier: GPL-2.0-or-later
// Loopback ports for tests that run servers: a free port, whether one accepts, waiting for one.
#pragma once

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <thread>

namespace ae::test {

namespace detail {
inline sockaddr_in loopback(int port) {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = htons(static_cast<std::uint16_t>(port));
  return a;
}
inline sockaddr* as_sockaddr(sockaddr_in& a) { return static_cast<sockaddr*>(static_cast<void*>(&a)); }
}  // namespace detail

/// A TCP port on 127.0.0.1 that was free a moment ago (bind to 0, read it back, close); 0 on failure.
inline int free_tcp_port() {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  if (fd < 0) return 0;
  sockaddr_in a = detail::loopback(0);
  socklen_t len = sizeof a;
  int port = 0;
  if (::bind(fd, detail::as_sockaddr(a), sizeof a) == 0 && ::getsockname(fd, detail::as_sockaddr(a), &len) == 0)
    port = ntohs(a.sin_port);
  ::close(fd);
  return port;
}

/// Does something accept connections on 127.0.0.1:`port` now?
inline bool tcp_port_open(int port) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  if (fd < 0) return false;
  sockaddr_in a = detail::loopback(port);
  const bool up = ::connect(fd, detail::as_sockaddr(a), sizeof a) == 0;
  ::close(fd);
  return up;
}

/// Wait up to `timeout` until something accepts connections on 127.0.0.1:`port`.
inline bool wait_for_port(int port, std::chrono::milliseconds timeout = std::chrono::milliseconds{8000}) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < end) {
    if (tcp_port_open(port)) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds{20});
  }
  return false;
}

/// Wait up to `timeout` until `path` exists (a pty link, a socket file).
inline bool wait_for_path(const std::filesystem::path& path, std::chrono::milliseconds timeout) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < end) {
    if (std::filesystem::exists(path)) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds{20});
  }
  return false;
}

}  // namespace ae::test
