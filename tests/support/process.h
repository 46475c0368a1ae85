// SPDX-License-Identifier: GPL-2.0-or-later
// Child processes for tests and benchmarks: whether a program is installed, a child we start
// and always reap (the destructor kills what still runs, by its own pid), a bounded run to
// completion, and a shell command with its output. A test can never hang or leave a process.
#pragma once

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace ae::test {

/// Where `exe` is: the first executable of that name on PATH, or `exe` itself when it has a
/// slash and is executable; nullopt when there is none.
inline std::optional<std::filesystem::path> find_program(const std::string& exe) {
  if (exe.empty()) return std::nullopt;
  if (exe.find('/') != std::string::npos) {
    if (::access(exe.c_str(), X_OK) == 0) return exe;
    return std::nullopt;
  }
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path != nullptr ? path : "/usr/bin:/bin");
  std::string dir;
  while (std::getline(dirs, dir, ':'))
    if (!dir.empty() && ::access((dir + "/" + exe).c_str(), X_OK) == 0) return std::filesystem::path(dir) / exe;
  return std::nullopt;
}

/// Is `exe` on PATH (or, with a slash, an executable file)?
inline bool have_program(const std::string& exe) { return find_program(exe).has_value(); }

/// The whole text of a file ("" when it cannot be read).
inline std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// A child process: stdin from /dev/null, stdout and stderr to the given files, or discarded
/// when a path is empty (stderr then stays on the test's own stderr if AE_PEER_DEBUG is set).
class Child {
 public:
  explicit Child(std::vector<std::string> argv, std::filesystem::path out = {}, std::filesystem::path err = {})
      : argv_{std::move(argv)}, out_{std::move(out)}, err_{std::move(err)} {
    start();
  }
  ~Child() { kill(); }
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;

  /// Start (again, after kill() or an exit) with the same arguments.
  void start() {
    if (running()) return;
    status_.reset();
    pid_ = ::fork();
    if (pid_ == 0) exec_child();
  }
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
    while (running() && std::chrono::steady_clock::now() < end)
      std::this_thread::sleep_for(std::chrono::milliseconds{10});
    if (!status_) return std::nullopt;
    if (WIFEXITED(*status_)) return WEXITSTATUS(*status_);
    return 128 + WTERMSIG(*status_);
  }
  /// Send `sig` and wait; SIGKILL if it does not go within `timeout`.
  std::optional<int> stop(int sig, std::chrono::milliseconds timeout) {
    if (running()) ::kill(pid_, sig);
    auto rc = wait(timeout);
    if (!rc && running()) kill();
    return rc;
  }
  /// SIGKILL and reap (nothing when not running).
  void kill() {
    if (!running()) return;
    ::kill(pid_, SIGKILL);
    int st = 0;
    ::waitpid(pid_, &st, 0);
    status_ = st;
  }
  [[nodiscard]] pid_t pid() const { return pid_; }
  [[nodiscard]] std::string out() const { return out_.empty() ? std::string{} : read_text(out_); }
  [[nodiscard]] std::string err() const { return err_.empty() ? std::string{} : read_text(err_); }

 private:
  [[noreturn]] void exec_child() {
    const int in = ::open("/dev/null", O_RDONLY);
    const auto sink = [](const std::filesystem::path& p) {
      return p.empty() ? ::open("/dev/null", O_WRONLY) : ::open(p.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    };
    ::dup2(in, 0);
    ::dup2(sink(out_), 1);
    if (!err_.empty() || std::getenv("AE_PEER_DEBUG") == nullptr) ::dup2(sink(err_), 2);
    std::vector<char*> args;
    for (auto& a : argv_) args.push_back(a.data());
    args.push_back(nullptr);
    ::execvp(args[0], args.data());
    ::_exit(127);
  }

  std::vector<std::string> argv_;
  std::filesystem::path out_, err_;
  pid_t pid_ = -1;
  std::optional<int> status_;
};

struct RunResult {
  std::optional<int> code;  // nullopt = killed after the timeout
  std::string out, err;
};

/// Run `argv` to completion within `timeout` (killed after it); its output goes to
/// dir/TAG.out and dir/TAG.err and is returned.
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

struct CommandResult {
  int exit_code = -1;  // -1 when killed by a signal: so a test expecting failure checks for > 0
  std::string output;  // stdout and stderr together
};

enum class Stderr { merge, discard };

/// `command` is run by /bin/sh; its stderr is merged into the captured output (or discarded).
inline CommandResult run_command(const std::string& command, Stderr err = Stderr::merge) {
  CommandResult result;
  const std::string redirect = err == Stderr::merge ? " 2>&1" : " 2>/dev/null";
  std::FILE* pipe = ::popen(("{ " + command + "\n}" + redirect).c_str(), "r");
  if (pipe == nullptr) return result;
  std::array<char, 4096> buffer{};
  std::size_t n = 0;
  while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0) result.output.append(buffer.data(), n);
  const int status = ::pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

/// `s` in single quotes for /bin/sh (a single quote inside becomes '\'').
inline std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

}  // namespace ae::test
