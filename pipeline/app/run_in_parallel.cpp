// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/app/run_in_parallel.h"

#include <algorithm>
#include <atomic>
#include <optional>
#include <thread>

namespace ae::app {

Status run_in_parallel(const std::vector<std::function<Status()>>& jobs, unsigned threads) {
  std::vector<std::optional<Status>> results(jobs.size());
  std::atomic<std::size_t> next{0};
  const auto worker = [&] {
    for (std::size_t i = next++; i < jobs.size(); i = next++) {
      try {
        results[i] = jobs[i]();
      } catch (const std::exception& e) {  // a job's bad_alloc must not take the process down unreported
        results[i] = fail(std::string("unexpected error: ") + e.what());
      }
    }
  };
  std::vector<std::thread> pool;
  const unsigned n = std::max(1u, std::min<unsigned>(threads, unsigned(jobs.size())));
  for (unsigned t = 1; t < n; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  for (const auto& r : results)
    if (r && !r->ok()) return *r;
  return ok();
}

}  // namespace ae::app
