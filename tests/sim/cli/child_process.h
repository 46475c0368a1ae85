// SPDX-License-Identifier: GPL-2.0-or-later
// Child processes for the edutainer-sim interoperability tests: spawn with output to files,
// wait with a bound, always reaped (the destructor kills what is still running), so a test can
// never hang or leave a process behind.
#pragma once

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

namespace ae::test {

/// Is `exe` on PATH (or an absolute path that exists)?
inline bool have_program(const std::string& exe) {
  if (exe.find('/') != std::string::npos) return ::access(exe.c_str(), X_OK) == 0;
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path != nullptr ? path : "/usr/bin:/bin");
  std::string dir;
  while (std::getline(dirs, dir, ':'))
    if (!dir.empty() && ::access((dir + "/" + exe).c_str(), X_OK) == 0) return true;
  return false;
}

inline std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// A TCP port that was free a moment ago (bind to 0, read it back, close).
inline int free_tcp_port() {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = 0;
  auto* sa = static_cast<sockaddr*>(static_cast<void*>(&a));
  socklen_t len = sizeof a;
  int port = 0;
  if (::bind(fd, sa, sizeof a) == 0 && ::getsockname(fd, sa, &len) == 0) port = ntohs(a.sin_port);
  ::close(fd);
  return port;
}

/// Wait until something accepts connections on 127.0.0.1:`port`.
inline bool wait_for_port(int port, std::chrono::milliseconds timeout) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < end) {
    const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    a.sin_port = htons(static_cast<std::uint16_t>(port));
    const bool up = ::connect(fd, static_cast<sockaddr*>(static_cast<void*>(&a)), sizeof a) == 0;
    ::close(fd);
    if (up) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds{20});
  }
  return false;
}

/// Wait until `path` exists.
inline bool wait_for_path(const std::filesystem::path& path, std::chrono::milliseconds timeout) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < end) {
    if (std::filesystem::exists(path)) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds{20});
  }
  return false;
}

class Child {
 public:
  /// Start `argv` with stdin from /dev/null and stdout/stderr to the given files.
  Child(const std::vector<std::string>& argv, const std::filesystem::path& out, const std::filesystem::path& err)
      : out_{out}, err_{err} {
    pid_ = ::fork();
    if (pid_ == 0) {
      const int in = ::open("/dev/null", O_RDONLY);
      const int o = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      const int e = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      ::dup2(in, 0);
      ::dup2(o, 1);
      ::dup2(e, 2);
      std::vector<char*> args;
      for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));  // NOLINT: execvp's signature
      args.push_back(nullptr);
      ::execvp(args[0], args.data());
      ::_exit(127);
    }
  }
  ~Child() {
    if (running()) {
      ::kill(pid_, SIGKILL);
      int st = 0;
      ::waitpid(pid_, &st, 0);
    }
  }
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;

  [[nodiscard]] bool running() {
    if (pid_ <= 0 || status_) return false;
    int st = 0;
    if (::waitpid(pid_, &st, WNOHANG) == pid_) {
      status_ = st;
      return false;
    }
    return true;
  }
  /// Exit code, 128 + signal for a signal death, or nullopt if still running after `timeout`.
  std::optional<int> wait(std::chrono::milliseconds timeout) {
    const auto end = std::chrono::steady_clock::now() + timeout;
    while (running() && std::chrono::steady_clock::now() < end) std::this_thread::sleep_for(std::chrono::milliseconds{10});
    if (!status_) return std::nullopt;
    if (WIFEXITED(*status_)) return WEXITSTATUS(*status_);
    return 128 + WTERMSIG(*status_);
  }
  /// Send `sig` and wait; SIGKILL if it does not go within `timeout`.
  std::optional<int> stop(int sig, std::chrono::milliseconds timeout) {
    if (running()) ::kill(pid_, sig);
    auto rc = wait(timeout);
    if (!rc && running()) {
      ::kill(pid_, SIGKILL);
      wait(std::chrono::milliseconds{2000});
    }
    return rc;
  }
  [[nodiscard]] std::string out() const { return read_text(out_); }
  [[nodiscard]] std::string err() const { return read_text(err_); }

 private:
  pid_t pid_ = -1;
  std::optional<int> status_;
  std::filesystem::path out_, err_;
};

struct RunResult {
  std::optional<int> code;  // nullopt = killed after the timeout
  std::string out, err;
};

/// Run to completion within `timeout` (killed after it).
inline RunResult run(const std::vector<std::string>& argv, const std::filesystem::path& dir, const std::string& tag,
                     std::chrono::milliseconds timeout) {
  Child c{argv, dir / (tag + ".out"), dir / (tag + ".err")};
  RunResult r;
  r.code = c.wait(timeout);
  if (!r.code) c.stop(SIGKILL, std::chrono::milliseconds{1000});
  r.out = c.out();
  r.err = c.err();
  return r;
}

}  // namespace ae::test
