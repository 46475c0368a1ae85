// SPDX-License-Identifier: GPL-2.0-or-later
// The project's one parallel-for: a few std::threads per call, bounded, and errors and
// exceptions carried back to the caller. No OpenCV, so the controller and the coming daemon can
// use it too (OpenCV's cv::parallel_for_ stays where images are split into rows).
//
//   parallel::parallel_for(n, [&](std::size_t i) { out[i] = f(in[i]); });        // void jobs
//   Status st = parallel::parallel_for_status(n, [&](std::size_t i) -> Status { ... });
//   Status st = parallel::run_tasks({[&] { return write_png(...); }, [&] { ... }});
//
// Rules, the same for every form:
// - Every index in [0, count) runs at most once, exactly once when nothing fails. Indices are
//   handed out in order, one at a time, so uneven items balance themselves.
// - Workers: min(count, max_workers or the process limit, the process limit). The calling
//   thread is one of them, so one worker means no thread is started.
// - After a failure (an exception or an error Status) no new index starts; the running ones
//   finish; then all workers are joined, and the failure of the LOWEST failing index is thrown
//   (exceptions) or returned (Status), so the answer does not depend on scheduling. A thrown
//   exception wins over an error Status.
// - Nested use runs serially on the calling worker: no deadlock and no oversubscription.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <type_traits>
#include <utility>
#include <vector>

#include "firmware_iface/core/result.h"

namespace ae::parallel {

/// The process-wide maximum number of workers of one call: the AE_THREADS environment variable
/// if it is a positive integer, else std::thread::hardware_concurrency() (at least 1), unless
/// set_worker_limit() was called.
[[nodiscard]] unsigned worker_limit();

/// Set the process-wide maximum (0 restores the default above). Affects calls started later.
void set_worker_limit(unsigned limit);

/// How many workers a call with `count` items and a per-call maximum `max_workers` (0 = no
/// per-call maximum) uses: 0 for no items, 1 when nested inside another call's worker.
[[nodiscard]] unsigned workers_for(std::size_t count, unsigned max_workers = 0);

namespace detail {
// Runs job(context, i, worker) for every index; job returns false to stop handing out new
// indices (an error was recorded by the caller's lambda). Rethrows the lowest index's exception.
void run_indices(std::size_t count, unsigned max_workers, bool (*job)(void*, std::size_t, unsigned), void* context);

template <typename Fn>
decltype(auto) call(Fn& fn, std::size_t i, unsigned worker) {
  if constexpr (std::is_invocable_v<Fn&, std::size_t, unsigned>) return fn(i, worker);
  else return fn(i);
}
}  // namespace detail

/// Call fn(i) for i in [0, count) on up to max_workers threads (0 = worker_limit()).
/// fn may also take (i, worker): worker < the number of workers numbers the thread running it,
/// for per-thread scratch space (size it with workers_for(count, m) and pass that as
/// max_workers).
/// @throws the exception of the lowest failing index, on the caller's thread, after every
///         worker stopped
template <typename Fn>
void parallel_for(std::size_t count, Fn&& fn, unsigned max_workers = 0) {
  auto job = [](void* c, std::size_t i, unsigned worker) {
    detail::call(*static_cast<std::remove_reference_t<Fn>*>(c), i, worker);
    return true;
  };
  detail::run_indices(count, max_workers, job, const_cast<void*>(static_cast<const void*>(&fn)));
}

/// Call fn(i) -> Status for i in [0, count) on up to max_workers threads (0 = worker_limit()).
/// @return ok, or the error of the lowest failing index (exceptions are rethrown as above)
template <typename Fn>
[[nodiscard]] Status parallel_for_status(std::size_t count, Fn&& fn, unsigned max_workers = 0) {
  std::vector<std::optional<Error>> errors(count);
  auto wrapped = [&fn, &errors](std::size_t i, unsigned worker) {
    Status st = detail::call(fn, i, worker);
    if (st.ok()) return true;
    errors[i] = st.error();
    return false;
  };
  auto job = [](void* c, std::size_t i, unsigned worker) { return (*static_cast<decltype(wrapped)*>(c))(i, worker); };
  detail::run_indices(count, max_workers, job, &wrapped);
  for (auto& e : errors)
    if (e) return std::move(*e);
  return ok();
}

/// Run heterogeneous tasks (each must be safe beside the others) on up to max_workers threads.
/// @return ok, or the error of the first failing task in list order (exceptions are rethrown)
[[nodiscard]] Status run_tasks(const std::vector<std::function<Status()>>& tasks, unsigned max_workers = 0);

/// The same for tasks that cannot fail other than by throwing.
void run_tasks(const std::vector<std::function<void()>>& tasks, unsigned max_workers = 0);

}  // namespace ae::parallel
