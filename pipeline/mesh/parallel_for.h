// SPDX-License-Identifier: GPL-2.0-or-later
// Internal: run fallible per-item jobs on a few std::threads; the error of the lowest failing
// index wins, so the reported error does not depend on scheduling.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <optional>
#include <thread>
#include <vector>

#include "firmware_iface/core/result.h"

namespace ae::mesh::detail {

/// Call job(i) for i in [0, n) on up to `threads` threads (0 = hardware concurrency).
/// Indices are handed out in order; after a failure no new index is started.
/// @return ok, or the error of the smallest failing index
template <typename Job>
[[nodiscard]] Status parallel_for(std::size_t n, unsigned threads, Job&& job) {
  unsigned count = threads != 0 ? threads : std::max(1u, std::thread::hardware_concurrency());
  count = static_cast<unsigned>(std::min<std::size_t>(count, n));
  std::vector<std::optional<Error>> errors(n);
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  auto worker = [&] {
    for (;;) {
      if (failed.load(std::memory_order_relaxed)) return;
      const std::size_t i = next.fetch_add(1);
      if (i >= n) return;
      Status st = job(i);
      if (!st) {
        errors[i] = st.error();
        failed.store(true);
      }
    }
  };
  if (count <= 1) {
    worker();
  } else {
    std::vector<std::thread> pool;
    pool.reserve(count - 1);
    for (unsigned t = 0; t + 1 < count; ++t) pool.emplace_back(worker);
    worker();
    for (std::thread& t : pool) t.join();
  }
  for (const auto& e : errors)
    if (e) return *e;
  return ok();
}

}  // namespace ae::mesh::detail
