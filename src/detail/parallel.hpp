#pragma once
// The project's one thread pool: job(i) for i in [0, count) on at most `threads` threads, TBB's
// (one pool for the process, so that nested calls, a suite's scenarios side by side each planning
// on several threads, share the cores instead of multiplying threads). Each job writes only its
// own result slot, so results do not depend on the thread count or the scheduling.

#include <atomic>
#include <cstddef>
#include <exception>
#include <mutex>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/partitioner.h>
#include <tbb/task_arena.h>

namespace riskpath::detail {

inline void rethrow(const std::exception_ptr& failure) {
  if (failure) std::rethrow_exception(failure);
}

/// Runs job(i) for every i: on the calling thread alone where `threads` is 1, on as many as the
/// machine has where it is 0; after a failure no new job starts, and of the jobs that failed the
/// lowest-numbered one's exception is rethrown (with several threads, which jobs had started by
/// then depends on the scheduling). While it waits, the calling thread takes only this call's
/// jobs (TBB's isolation): a plan in a batch never runs another plan inside its own time.
template <class Job>
void parallel_for(std::size_t count, unsigned threads, const Job& job) {
  std::atomic<bool> stop{false};
  std::mutex mutex;
  std::size_t failed_index = count;
  std::exception_ptr failure;
  const auto run = [&](std::size_t i) {
    if (stop.load(std::memory_order_relaxed)) return;
    try {
      job(i);
    } catch (...) {
      const std::lock_guard<std::mutex> lock(mutex);
      if (i < failed_index) {
        failed_index = i;
        failure = std::current_exception();
      }
      stop.store(true);
    }
  };
  if (threads == 1 || count <= 1) {
    for (std::size_t i = 0; i < count; ++i) run(i);
    return rethrow(failure);
  }
  const auto all = [&] {
    tbb::this_task_arena::isolate([&] {
      tbb::parallel_for(tbb::blocked_range<std::size_t>(0, count, 1),
                        [&](const tbb::blocked_range<std::size_t>& r) {
                          for (std::size_t i = r.begin(); i != r.end(); ++i) run(i);
                        },
                        tbb::simple_partitioner());
    });
  };
  // The current arena where it has no more threads than asked (an arena of one's own costs some
  // tens of microseconds, a share of a millisecond's plan).
  if (threads == 0 || static_cast<int>(std::min(threads, 1024u)) >= tbb::this_task_arena::max_concurrency()) {
    all();
  } else {
    tbb::task_arena arena(static_cast<int>(threads));
    arena.execute(all);
  }
  rethrow(failure);
}

}  // namespace riskpath::detail
