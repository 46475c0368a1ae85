// SPDX-License-Identifier: GPL-2.0-or-later
#include "controller/devices/backoff.h"

#include <algorithm>

namespace ae::controller {

Backoff::Backoff(BackoffPolicy policy, std::uint64_t seed)
    : policy_{policy}, current_{policy.initial}, rng_{seed} {}

std::chrono::milliseconds Backoff::next() {
  const double nominal = double(current_.count());
  std::uniform_real_distribution<double> spread(1.0 - policy_.jitter, 1.0 + policy_.jitter);
  const double jittered = policy_.jitter > 0 ? nominal * spread(rng_) : nominal;
  const auto delay = std::chrono::milliseconds(std::max<long long>(1, static_cast<long long>(jittered)));
  current_ = std::min(policy_.ceiling,
                      std::chrono::milliseconds(static_cast<long long>(nominal * policy_.factor)));
  ++attempts_;
  return delay;
}

void Backoff::reset() {
  current_ = policy_.initial;
  attempts_ = 0;
}

}  // namespace ae::controller
