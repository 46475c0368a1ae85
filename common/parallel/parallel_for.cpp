// SPDX-License-Identifier: GPL-2.0-or-later
#include "common/parallel/parallel_for.h"

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstdlib>
#include <exception>
#include <mutex>
#include <thread>

namespace ae::parallel {

namespace {

std::atomic<unsigned> g_limit{0};     // 0 = default
thread_local bool t_inside = false;   // this thread is running a job of some call

unsigned default_limit() {
  static const unsigned value = [] {
    if (const char* env = std::getenv("AE_THREADS"); env != nullptr && *env != '\0') {
      char* end = nullptr;
      errno = 0;
      const unsigned long v = std::strtoul(env, &end, 10);
      if (errno == 0 && *end == '\0' && env[0] != '-' && v > 0 && v <= 1024) return static_cast<unsigned>(v);
    }
    return std::max(1u, std::thread::hardware_concurrency());
  }();
  return value;
}

}  // namespace

unsigned worker_limit() {
  const unsigned set = g_limit.load(std::memory_order_relaxed);
  return set != 0 ? set : default_limit();
}

void set_worker_limit(unsigned limit) { g_limit.store(limit, std::memory_order_relaxed); }

unsigned workers_for(std::size_t count, unsigned max_workers) {
  if (count == 0) return 0;
  if (t_inside) return 1;
  unsigned n = worker_limit();
  if (max_workers != 0) n = std::min(n, max_workers);
  return static_cast<unsigned>(std::min<std::size_t>(n, count));
}

namespace detail {

void run_indices(std::size_t count, unsigned max_workers, bool (*job)(void*, std::size_t, unsigned), void* context) {
  const unsigned workers = workers_for(count, max_workers);
  if (workers == 0) return;
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};
  std::mutex failure_mutex;
  std::exception_ptr failure;
  std::size_t failure_index = count;
  const auto worker = [&](unsigned id) {
    const bool was_inside = t_inside;
    t_inside = true;
    while (!stop.load(std::memory_order_relaxed)) {
      const std::size_t i = next.fetch_add(1, std::memory_order_relaxed);
      if (i >= count) break;
      try {
        if (!job(context, i, id)) stop.store(true, std::memory_order_relaxed);
      } catch (...) {
        const std::lock_guard lock(failure_mutex);
        if (i < failure_index) {
          failure_index = i;
          failure = std::current_exception();
        }
        stop.store(true, std::memory_order_relaxed);
      }
    }
    t_inside = was_inside;
  };
  if (workers == 1) {
    worker(0);
  } else {
    std::vector<std::thread> pool;
    pool.reserve(workers - 1);
    try {
      for (unsigned t = 1; t < workers; ++t) pool.emplace_back(worker, t);
    } catch (...) {  // no thread for more workers (resource limits): the started ones and this one do the work
    }
    worker(0);
    for (std::thread& t : pool) t.join();
  }
  if (failure) std::rethrow_exception(failure);
}

}  // namespace detail

Status run_tasks(const std::vector<std::function<Status()>>& tasks, unsigned max_workers) {
  return parallel_for_status(tasks.size(), [&tasks](std::size_t i) { return tasks[i](); }, max_workers);
}

void run_tasks(const std::vector<std::function<void()>>& tasks, unsigned max_workers) {
  parallel_for(tasks.size(), [&tasks](std::size_t i) { tasks[i](); }, max_workers);
}

}  // namespace ae::parallel
