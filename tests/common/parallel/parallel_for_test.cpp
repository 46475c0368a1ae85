// SPDX-License-Identifier: GPL-2.0-or-later
#include "common/parallel/parallel_for.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>
#include <vector>

namespace ae::parallel {
namespace {

// Restores the process-wide limit a test changes.
struct LimitGuard {
  explicit LimitGuard(unsigned n) { set_worker_limit(n); }
  ~LimitGuard() { set_worker_limit(0); }
  LimitGuard(const LimitGuard&) = delete;
  LimitGuard& operator=(const LimitGuard&) = delete;
};

TEST(ParallelFor, EveryIndexRunsExactlyOnce) {
  const LimitGuard limit(4);  // more workers than cores: contention on the counter
  for (std::size_t n : {std::size_t{2}, std::size_t{3}, std::size_t{17}, std::size_t{10000}}) {
    std::vector<std::atomic<int>> hits(n);
    parallel_for(n, [&](std::size_t i) { hits[i].fetch_add(1); });
    for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(hits[i].load(), 1) << "n " << n << " index " << i;
  }
}

TEST(ParallelFor, ZeroItemsCallNothingAndOneItemRunsOnTheCaller) {
  int calls = 0;
  parallel_for(0, [&](std::size_t) { ++calls; });
  EXPECT_EQ(calls, 0);
  EXPECT_TRUE(parallel_for_status(0, [&](std::size_t) -> Status { return fail("never"); }).ok());
  EXPECT_TRUE(run_tasks(std::vector<std::function<Status()>>{}).ok());
  std::thread::id seen;
  parallel_for(1, [&](std::size_t i) {
    EXPECT_EQ(i, 0u);
    seen = std::this_thread::get_id();
    ++calls;
  });
  EXPECT_EQ(calls, 1);
  EXPECT_EQ(seen, std::this_thread::get_id());
  EXPECT_EQ(workers_for(0), 0u);
  EXPECT_EQ(workers_for(1), 1u);
}

TEST(ParallelFor, WorkerCountIsBounded) {
  const LimitGuard limit(3);
  EXPECT_EQ(worker_limit(), 3u);
  EXPECT_EQ(workers_for(100), 3u);
  EXPECT_EQ(workers_for(100, 2), 2u);
  EXPECT_EQ(workers_for(2, 8), 2u);
  std::mutex m;
  std::set<std::thread::id> threads;
  std::atomic<int> running{0}, peak{0};
  parallel_for(64, [&](std::size_t) {
    const int now = ++running;
    int p = peak.load();
    while (now > p && !peak.compare_exchange_weak(p, now)) {
    }
    std::this_thread::sleep_for(std::chrono::microseconds(200));
    --running;
    const std::lock_guard lock(m);
    threads.insert(std::this_thread::get_id());
  });
  EXPECT_LE(peak.load(), 3);
  EXPECT_LE(threads.size(), 3u);
  set_worker_limit(0);
  EXPECT_GE(worker_limit(), 1u);  // the default again
}

TEST(ParallelFor, ExceptionFromAWorkerReachesTheCallerAfterAllStop) {
  const LimitGuard limit(4);
  std::atomic<int> running{0};
  std::atomic<int> started{0};
  try {
    parallel_for(1000, [&](std::size_t i) {
      ++running;
      ++started;
      std::this_thread::sleep_for(std::chrono::microseconds(50));
      --running;
      if (i == 7) throw std::runtime_error("item 7");
    });
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "item 7");
    EXPECT_EQ(running.load(), 0);  // every worker stopped before the rethrow
  }
  EXPECT_LT(started.load(), 1000);  // no new index after the failure
}

TEST(ParallelFor, LowestFailingIndexWinsWhateverTheScheduling) {
  const LimitGuard limit(4);
  for (int round = 0; round < 20; ++round) {
    try {
      parallel_for(200, [&](std::size_t i) {
        if (i == 150) throw std::out_of_range("late");
        if (i == 3) {
          std::this_thread::sleep_for(std::chrono::milliseconds(2));
          throw std::invalid_argument("early");
        }
      });
      FAIL() << "no exception";
    } catch (const std::invalid_argument& e) {
      EXPECT_STREQ(e.what(), "early");
    } catch (const std::out_of_range&) {
      // index 150 can only have started if index 3 had, and 3 then fails too and is lower
      FAIL() << "a higher index's exception won";
    }
  }
}

TEST(ParallelFor, StatusFormReturnsTheLowestError) {
  const LimitGuard limit(3);
  std::vector<std::atomic<int>> hits(50);
  Status st = parallel_for_status(50, [&](std::size_t i) -> Status {
    hits[i].fetch_add(1);
    if (i == 40) return fail(ErrorKind::not_found, "failed to open item 40");
    if (i == 9) return fail(ErrorKind::io, "failed to read item 9");
    return ok();
  });
  ASSERT_FALSE(st.ok());
  EXPECT_EQ(st.error().message(), "failed to read item 9");
  EXPECT_EQ(st.error().kind(), ErrorKind::io);
  for (std::size_t i = 0; i <= 9; ++i) EXPECT_EQ(hits[i].load(), 1) << i;  // all lower indices ran
  for (auto& h : hits) EXPECT_LE(h.load(), 1);
  EXPECT_TRUE(parallel_for_status(50, [](std::size_t) { return ok(); }).ok());
}

TEST(ParallelFor, StatusFormCarriesExceptionsToo) {
  EXPECT_THROW((void)parallel_for_status(5, [](std::size_t i) -> Status {
                 if (i == 2) throw std::bad_alloc();
                 return ok();
               }),
               std::bad_alloc);
}

TEST(ParallelFor, RunTasksRunsHeterogeneousJobsAndReportsTheFirstInListOrder) {
  const LimitGuard limit(2);
  std::atomic<int> a{0}, b{0}, c{0};
  std::vector<std::function<Status()>> tasks = {
      [&] { ++a; return ok(); },
      [&] { ++b; std::this_thread::sleep_for(std::chrono::milliseconds(5)); return Status(fail("failed to write b")); },
      [&] { ++c; return Status(fail("failed to write c")); },
  };
  Status st = run_tasks(tasks);
  ASSERT_FALSE(st.ok());
  EXPECT_EQ(st.error().message(), "failed to write b");
  EXPECT_EQ(a.load(), 1);
  EXPECT_EQ(b.load(), 1);
  EXPECT_LE(c.load(), 1);
  std::atomic<int> sum{0};
  run_tasks(std::vector<std::function<void()>>{[&] { sum += 1; }, [&] { sum += 10; }, [&] { sum += 100; }});
  EXPECT_EQ(sum.load(), 111);
  EXPECT_THROW(run_tasks(std::vector<std::function<void()>>{[] {}, [] { throw std::logic_error("x"); }}), std::logic_error);
}

TEST(ParallelFor, NestedUseDoesNotDeadlockAndRunsEveryInnerIndex) {
  const LimitGuard limit(2);
  std::atomic<int> total{0};
  std::atomic<unsigned> inner_workers{0};
  parallel_for(8, [&](std::size_t) {
    inner_workers = std::max(inner_workers.load(), workers_for(100));
    parallel_for(100, [&](std::size_t) {
      parallel_for(3, [&](std::size_t) { ++total; });
    });
  });
  EXPECT_EQ(total.load(), 8 * 100 * 3);
  EXPECT_EQ(inner_workers.load(), 1u);  // nested calls run on their worker
  EXPECT_EQ(workers_for(100), 2u);      // and the caller is outside again afterwards
  // An exception from a nested call reaches the outermost caller.
  EXPECT_THROW(parallel_for(4, [&](std::size_t i) {
                 parallel_for(4, [&](std::size_t j) {
                   if (i == 2 && j == 3) throw std::runtime_error("inner");
                 });
               }),
               std::runtime_error);
  EXPECT_EQ(workers_for(100), 2u);  // the flag is reset after an exception too
}

}  // namespace
}  // namespace ae::parallel
