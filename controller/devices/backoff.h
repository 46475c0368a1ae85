// SPDX-License-Identifier: GPL-2.0-or-later
// Reconnect delays: exponential from `initial`, doubling to `ceiling`, with +/- `jitter` so a
// room of devices that dropped together does not reconnect in lockstep. Never gives up.
#pragma once

#include <chrono>
#include <cstdint>
#include <random>

namespace ae::controller {

struct BackoffPolicy {
  std::chrono::milliseconds initial{500};
  std::chrono::milliseconds ceiling{30000};
  double factor = 2.0;
  double jitter = 0.2;  // fraction: 0.2 = each delay within +/- 20 % of the nominal
};

class Backoff {
 public:
  /// @param[in] seed  fixed in tests for reproducible delays
  explicit Backoff(BackoffPolicy policy = {}, std::uint64_t seed = 0x5eed);
  /// The delay before the next attempt; grows with each call until reset().
  [[nodiscard]] std::chrono::milliseconds next();
  /// The nominal (unjittered) delay next() will centre on.
  [[nodiscard]] std::chrono::milliseconds nominal() const { return current_; }
  void reset();
  [[nodiscard]] int attempts() const { return attempts_; }

 private:
  BackoffPolicy policy_;
  std::chrono::milliseconds current_;
  int attempts_ = 0;
  std::mt19937_64 rng_;
};

}  // namespace ae::controller
