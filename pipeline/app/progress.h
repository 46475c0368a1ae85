// SPDX-License-Identifier: GPL-2.0-or-later
// Progress of long steps: a bar on a terminal, plain lines otherwise (logs, CI, pipes).
#pragma once

#include <chrono>
#include <cstdio>
#include <mutex>
#include <string>
#include <string_view>
#include <vector>

namespace ae::app {

class Progress {
 public:
  virtual ~Progress() = default;
  /// A new step begins ("rendering bones").
  virtual void begin(std::string_view step) = 0;
  /// Fraction done of the current step, 0..1.
  virtual void update(double fraction) = 0;
  /// The current step is done.
  virtual void end() = 0;
  /// A warning that the user should read (mixed inks, open meshes).
  virtual void warn(std::string_view message) = 0;
};

/// Writes to a stdio stream; draws a bar when the stream is a terminal.
class StreamProgress final : public Progress {
 public:
  explicit StreamProgress(std::FILE* stream, bool quiet = false);
  void begin(std::string_view step) override;
  void update(double fraction) override;
  void end() override;
  void warn(std::string_view message) override;

 private:
  void draw(double fraction);
  std::FILE* stream_;
  bool quiet_;
  bool terminal_;
  std::string step_;
  std::chrono::steady_clock::time_point started_;
  int last_percent_ = -1;
};

/// Passes everything on to another Progress and keeps each warning, for the report. warn() may
/// be called from several threads.
class WarningLog final : public Progress {
 public:
  explicit WarningLog(Progress& inner) : inner_{inner} {}
  void begin(std::string_view step) override { inner_.begin(step); }
  void update(double fraction) override { inner_.update(fraction); }
  void end() override { inner_.end(); }
  void warn(std::string_view message) override;
  /// The warnings so far, in the order they were given.
  [[nodiscard]] std::vector<std::string> warnings() const;

 private:
  Progress& inner_;
  mutable std::mutex mutex_;
  std::vector<std::string> warnings_;
};

/// Discards everything (tests, library use).
class NullProgress final : public Progress {
 public:
  void begin(std::string_view) override {}
  void update(double) override {}
  void end() override {}
  void warn(std::string_view) override {}
};

}  // namespace ae::app
