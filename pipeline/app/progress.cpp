// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/app/progress.h"

#include <unistd.h>

#include <algorithm>

namespace ae::app {

StreamProgress::StreamProgress(std::FILE* stream, bool quiet)
    : stream_{stream}, quiet_{quiet}, terminal_{::isatty(::fileno(stream)) == 1} {}

void StreamProgress::begin(std::string_view step) {
  step_ = std::string(step);
  started_ = std::chrono::steady_clock::now();
  last_percent_ = -1;
  if (quiet_) return;
  if (terminal_) draw(0.0);
  else std::fprintf(stream_, "%s ...\n", step_.c_str());
}

void StreamProgress::update(double fraction) {
  if (quiet_ || !terminal_) return;
  draw(fraction);
}

void StreamProgress::end() {
  if (quiet_) return;
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
  if (terminal_) std::fprintf(stream_, "\r\033[K");
  std::fprintf(stream_, "%s: done in %.2f s\n", step_.c_str(), seconds);
  std::fflush(stream_);
}

void StreamProgress::warn(std::string_view message) {
  if (terminal_) std::fprintf(stream_, "\r\033[K");
  std::fprintf(stream_, "warning: %.*s\n", int(message.size()), message.data());
  std::fflush(stream_);
}

void StreamProgress::draw(double fraction) {
  const int percent = int(std::clamp(fraction, 0.0, 1.0) * 100.0);
  if (percent == last_percent_) return;
  last_percent_ = percent;
  constexpr int kWidth = 30;
  const int filled = percent * kWidth / 100;
  std::fprintf(stream_, "\r\033[K%-28.28s [%.*s%*s] %3d%%", step_.c_str(), filled,
               "==============================", kWidth - filled, "", percent);
  std::fflush(stream_);
}

void WarningLog::warn(std::string_view message) {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    warnings_.emplace_back(message);
  }
  inner_.warn(message);
}

std::vector<std::string> WarningLog::warnings() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return warnings_;
}

}  // namespace ae::app
