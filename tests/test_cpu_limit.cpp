// The bound kept around every COBYLA run (detail::run_with_cpu_limit): a call that spins without
// calling back is abandoned once the thread has spent the limit's CPU time so; one that returns, or
// keeps calling back, finishes, however long it takes.
#include <gtest/gtest.h>

#include <chrono>
#include <ctime>

#include <sys/wait.h>
#include <unistd.h>

#include "optimize/detail/cpu_limit.hpp"

namespace riskpath {
namespace {

void spin_for_ever(void* count) {
  volatile unsigned long& n = *static_cast<volatile unsigned long*>(count);
  while (true) n = n + 1;
}

TEST(CpuLimitTest, AbandonsACallThatSpins) {
  // The guard kept around every COBYLA run: a call that never returns is abandoned once the thread
  // has spent its CPU time in it.
  unsigned long count = 0;
  const auto begin = std::chrono::steady_clock::now();
  EXPECT_FALSE(detail::run_with_cpu_limit(20.0, spin_for_ever, &count));
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - begin).count();
  EXPECT_GT(count, 0u);
  EXPECT_GE(ms, 19.0);
  EXPECT_LT(ms, 5000.0);
}

TEST(CpuLimitTest, AbandonsAgainOnTheSameThreadAfterACallWasAbandoned) {
  // The thread's timer is kept between runs, and the jump out of its signal handler must leave
  // the signal unblocked: else a second call that spins is never abandoned.
  for (int run = 0; run < 3; ++run) {
    unsigned long count = 0;
    const auto begin = std::chrono::steady_clock::now();
    EXPECT_FALSE(detail::run_with_cpu_limit(20.0, spin_for_ever, &count)) << "run " << run;
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - begin).count();
    EXPECT_GE(ms, 19.0) << "run " << run;
    EXPECT_LT(ms, 5000.0) << "run " << run;
  }
}

void add_one(void* count) { ++*static_cast<unsigned long*>(count); }

/// 60 x (1 ms of work outside a callback, then a callback of 1 ms): 120 ms in all, six times the
/// limit, never 20 ms without a callback.
void work_and_call_back(void* count) {
  const auto busy = [](double ms) {
    const std::clock_t end = std::clock() + static_cast<std::clock_t>(ms * CLOCKS_PER_SEC / 1000.0);
    while (std::clock() < end) {
    }
  };
  for (int i = 0; i < 60; ++i) {
    busy(1.0);
    const detail::CallbackScope scope;
    busy(1.0);
    ++*static_cast<unsigned long*>(count);
  }
}

TEST(CpuLimitTest, LetsACallThatKeepsCallingBackFinish) {
  // Regression: a bound on the whole call cut slow (ASan) COBYLA runs short inside NLopt's own
  // code, where the jump leaked its work arrays or deadlocked on the allocator's lock.
  unsigned long count = 0;
  EXPECT_TRUE(detail::run_with_cpu_limit(20.0, work_and_call_back, &count));
  EXPECT_EQ(count, 60u);
}

void one_long_callback(void* count) {
  const detail::CallbackScope scope;
  const std::clock_t end = std::clock() + static_cast<std::clock_t>(0.06 * CLOCKS_PER_SEC);
  while (std::clock() < end) {
  }
  ++*static_cast<unsigned long*>(count);
}

TEST(CpuLimitTest, NeverCutsACallbackShort) {
  unsigned long count = 0;
  EXPECT_TRUE(detail::run_with_cpu_limit(20.0, one_long_callback, &count));
  EXPECT_EQ(count, 1u);
}

TEST(CpuLimitTest, LetsACallThatReturnsFinish) {
  unsigned long count = 0;
  EXPECT_TRUE(detail::run_with_cpu_limit(20.0, add_one, &count));
  EXPECT_EQ(count, 1u);
}

TEST(CpuLimitTest, AbandonsACallThatSpinsInAForkedChild) {
  // A child does not inherit its parent's timers: the thread's timer, made before the fork, must
  // be made again there (else the child's calls run unbounded, or set another thread's timer).
  unsigned long count = 0;
  ASSERT_TRUE(detail::run_with_cpu_limit(20.0, add_one, &count));  // this thread's timer exists
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    alarm(10);  // a spin that is never abandoned ends here, by SIGALRM
    _exit(detail::run_with_cpu_limit(20.0, spin_for_ever, &count) ? 1 : 0);
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status)) << "the child's spin was not abandoned (signal " << WTERMSIG(status) << ")";
  EXPECT_EQ(WEXITSTATUS(status), 0);
}

}  // namespace
}  // namespace riskpath
