// SPDX-License-Identifier: GPL-2.0-or-later
#include "controller/transport/presence_tracker.h"

namespace ae::controller {

PresenceTracker::PresenceTracker(Enumerate enumerate, std::chrono::milliseconds period)
    : enumerate_{std::move(enumerate)}, period_{period} {}

Result<std::vector<PresenceChange>> PresenceTracker::tick(ClockTime now) {
  std::vector<PresenceChange> changes;
  if (last_ && now < next_) return changes;
  last_ = now;
  next_ = now + period_;
  auto keys = enumerate_();
  if (!keys) return keys.error().context("failed to rescan devices");
  const std::set<std::string> seen(keys->begin(), keys->end());
  for (const auto& k : seen)
    if (!present_.contains(k)) changes.push_back({PresenceChange::Kind::arrived, k});
  for (const auto& k : present_)
    if (!seen.contains(k)) changes.push_back({PresenceChange::Kind::left, k});
  present_ = seen;
  return changes;
}

}  // namespace ae::controller
