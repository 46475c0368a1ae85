// SPDX-License-Identifier: GPL-2.0-or-later
// What the daemon's tests share: show files written for a test, a fake systemd notify socket
// (a unix datagram socket the test binds and reads), and the simulator's JSON-lines light log.
#pragma once

#include <poll.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "tests/support/paths.h"

namespace ae::test::daemon {

/// The minimal show with short steps, on `address` (a Modbus sim or sim:NAME); `extra`
/// is top-level keys put first.
inline std::string rgb_show(const std::string& address, int dwell_ms, int fade_ms, const std::string& extra = "") {
  std::ostringstream s;
  s << extra << "[api]\nlisten = \"127.0.0.1:0\"\n\n"
    << "[[station]]\nname = \"knee\"\nlights = [ { address = \"" << address
    << "\", role = \"external\" } ]\nprogram = \"rgb\"\n\n[program.rgb]\nsteps = [\n";
  for (const char* light : {"red", "green", "blue"})
    s << "  { light = \"" << light << "\", dwell_ms = " << dwell_ms << ", fade_ms = " << fade_ms << " },\n";
  s << "]\n";
  return s.str();
}

/// The same with an unknown program on line 7 (the error must name show.toml:7).
inline std::string broken_show() {
  return "[api]\nlisten = \"127.0.0.1:0\"\n\n[[station]]\nname = \"knee\"\nlights = [ { address = \"sim:knee\" } ]\n"
         "program = \"rbg\"\n\n[program.rgb]\nsteps = [ { light = \"red\", dwell_ms = 400, fade_ms = 100 } ]\n";
}

inline void write_file(const std::filesystem::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::trunc);
  out << text;
}

inline std::string modbus_address(int port) {
  return "modbus-tcp://127.0.0.1:" + std::to_string(port) + "/1?map=wirenboard-mrgb";
}

/// `edutainer-sim modbus` as a wirenboard-mrgb unit on 127.0.0.1:`port`, its light log at `log`.
inline std::vector<std::string> modbus_sim_argv(int port, const std::filesystem::path& log) {
  return {executable("edutainer-sim").string(),
          "modbus",
          "--tcp",
          "127.0.0.1:" + std::to_string(port),
          "--map",
          "wirenboard-mrgb",
          "--log",
          log.string(),
          "-q",
          "--maps-dir",
          source_path("configs/devices").string()};
}

/// A unix datagram socket standing in for systemd's NOTIFY_SOCKET.
class NotifySocket {
 public:
  explicit NotifySocket(std::filesystem::path path) : path_{std::move(path)} {
    fd_ = ::socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC, 0);
    sockaddr_un a{};
    a.sun_family = AF_UNIX;
    std::strncpy(a.sun_path, path_.c_str(), sizeof a.sun_path - 1);
    bound_ = ::bind(fd_, static_cast<sockaddr*>(static_cast<void*>(&a)), sizeof a) == 0;
  }
  ~NotifySocket() {
    if (fd_ >= 0) ::close(fd_);
    std::error_code ec;
    std::filesystem::remove(path_, ec);
  }
  NotifySocket(const NotifySocket&) = delete;
  NotifySocket& operator=(const NotifySocket&) = delete;

  [[nodiscard]] bool bound() const { return bound_; }
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }

  /// Messages until one contains `needle` (returned last) or `timeout` passes (nullopt then).
  std::optional<std::string> wait_for(const std::string& needle, std::chrono::milliseconds timeout) {
    const auto end = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < end) {
      pollfd p{fd_, POLLIN, 0};
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(end - std::chrono::steady_clock::now());
      if (::poll(&p, 1, static_cast<int>(std::max<long long>(left.count(), 1))) <= 0) continue;
      char buf[4096];
      const ssize_t n = ::recv(fd_, buf, sizeof buf, 0);
      if (n <= 0) continue;
      std::string m(buf, static_cast<std::size_t>(n));
      received_.push_back(m);
      if (m.find(needle) != std::string::npos) return m;
    }
    return std::nullopt;
  }
  [[nodiscard]] const std::vector<std::string>& received() const { return received_; }

 private:
  std::filesystem::path path_;
  int fd_ = -1;
  bool bound_ = false;
  std::vector<std::string> received_;
};

struct LogLine {
  double t = 0, r = 0, g = 0, b = 0, w = 0;
};

/// The simulator's light log: {"t": s, "r": .., "g": .., "b": .., "w": ..} per line.
inline std::vector<LogLine> read_light_log(const std::filesystem::path& p) {
  std::vector<LogLine> out;
  std::ifstream in(p);
  std::string line;
  while (std::getline(in, line)) {
    LogLine l;
    if (std::sscanf(line.c_str(), "{\"t\": %lf, \"r\": %lf, \"g\": %lf, \"b\": %lf, \"w\": %lf}", &l.t, &l.r, &l.g,
                    &l.b, &l.w) == 5)
      out.push_back(l);
  }
  return out;
}

/// The light at time `t`: the last line at or before it.
inline std::optional<LogLine> light_at(const std::vector<LogLine>& log, double t) {
  std::optional<LogLine> at;
  for (const auto& l : log)
    if (l.t <= t) at = l;
  return at;
}

/// Where a channel rises from exactly 0 (a step's transition begins): (time, channel 0 r 1 g 2 b).
inline std::vector<std::pair<double, int>> rising_edges(const std::vector<LogLine>& log) {
  std::vector<std::pair<double, int>> out;
  double prev[3] = {0, 0, 0};
  for (const auto& l : log) {
    const double now[3] = {l.r, l.g, l.b};
    for (int c = 0; c < 3; ++c)
      if (prev[c] == 0.0 && now[c] > 0.0) out.emplace_back(l.t, c);
    for (int c = 0; c < 3; ++c) prev[c] = now[c];
  }
  return out;
}

/// How often `needle` occurs in `text`.
inline std::size_t count(const std::string& text, const std::string& needle) {
  std::size_t n = 0;
  for (auto at = text.find(needle); at != std::string::npos; at = text.find(needle, at + needle.size())) ++n;
  return n;
}

/// Poll `done` every 20 ms until it holds or `timeout` passes.
inline bool eventually(const std::function<bool()>& done, std::chrono::milliseconds timeout) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < end) {
    if (done()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return done();
}

}  // namespace ae::test::daemon
