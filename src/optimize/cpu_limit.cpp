#include "optimize/detail/cpu_limit.hpp"

#include <algorithm>
#include <atomic>
#include <csetjmp>
#include <csignal>
#include <ctime>
#include <mutex>

#include <pthread.h>
#include <sys/syscall.h>
#include <unistd.h>

namespace riskpath::detail {
namespace {

struct Guard {
  sigjmp_buf* jump = nullptr;  // where the limit returns to, while armed
  volatile sig_atomic_t in_callback = 0;
  volatile sig_atomic_t callbacks = 0;  // callbacks entered since the limit was armed
  volatile sig_atomic_t seen = 0;       // `callbacks` at the timer's last tick
};

thread_local Guard guard;

int limit_signal() { return SIGRTMIN + 3; }

/// Counts the forks this process came through: a child does not inherit its parent's timers, and
/// a thread's timer made before a fork is not the child's.
std::atomic<unsigned> fork_generation{0};

/// Each tick of the timer: a call that has entered a callback since the last tick, or is in one,
/// is making progress; one that has not is abandoned.
void on_limit(int) {
  Guard& g = guard;
  if (g.jump == nullptr) return;
  if (g.in_callback != 0 || g.callbacks != g.seen) {
    g.seen = g.callbacks;
    return;
  }
  siglongjmp(*g.jump, 1);
}

void install_handler() {
  static std::once_flag once;
  std::call_once(once, [] {
    struct sigaction action = {};
    action.sa_handler = on_limit;
    // Not blocked while handled: the jump out of the handler then leaves the thread's mask as it
    // was, and sigsetjmp need not save it (a system call per run).
    action.sa_flags = SA_NODEFER;
    sigemptyset(&action.sa_mask);
    sigaction(limit_signal(), &action, nullptr);
    pthread_atfork(nullptr, nullptr, [] { fork_generation.fetch_add(1, std::memory_order_relaxed); });
  });
}

/// The calling thread's CPU-time timer, made at its first run and kept until the thread ends
/// (armed only during a run): two system calls a run instead of five. Made again where a run
/// finds none (its making failed) or one from before a fork.
class ThreadTimer {
 public:
  ThreadTimer() = default;
  ~ThreadTimer() {
    if (ours()) timer_delete(timer_);
  }
  ThreadTimer(const ThreadTimer&) = delete;
  ThreadTimer& operator=(const ThreadTimer&) = delete;

  /// Ticks every `ns` of the thread's CPU time (0: none); false where there is no timer to set.
  bool set(long long ns) {
    if (!ours() && !make()) return false;
    struct itimerspec when = {};
    when.it_value.tv_sec = static_cast<time_t>(ns / 1000000000LL);
    when.it_value.tv_nsec = static_cast<long>(ns % 1000000000LL);
    when.it_interval = when.it_value;
    return timer_settime(timer_, 0, &when, nullptr) == 0;
  }

 private:
  bool ours() const { return made_ && generation_ == fork_generation.load(std::memory_order_relaxed); }
  bool make() {
    struct sigevent event = {};
    event.sigev_notify = SIGEV_THREAD_ID;
    event.sigev_signo = limit_signal();
    event._sigev_un._tid = static_cast<pid_t>(syscall(SYS_gettid));
    generation_ = fork_generation.load(std::memory_order_relaxed);
    made_ = timer_create(CLOCK_THREAD_CPUTIME_ID, &event, &timer_) == 0;
    return made_;
  }

  timer_t timer_{};
  bool made_ = false;
  unsigned generation_ = 0;  // fork_generation when timer_ was made
};

}  // namespace

bool run_with_cpu_limit(double cpu_ms, void (*body)(void*), void* data) {
  install_handler();
  thread_local ThreadTimer timer;
  Guard& g = guard;
  sigjmp_buf jump;
  g.in_callback = 0;
  g.callbacks = 0;  // one run's count: bounded by its evaluations, never overflows
  g.seen = 0;
  volatile bool finished = false;  // volatile: read after a siglongjmp
  if (sigsetjmp(jump, 0) == 0) {
    g.jump = &jump;
    if (!timer.set(std::max(1LL, static_cast<long long>(cpu_ms * 1e6)))) {
      g.jump = nullptr;  // no timer to be had: run unbounded
      body(data);
      return true;
    }
    body(data);
    finished = true;
  }
  g.jump = nullptr;
  timer.set(0);
  return finished;
}

CallbackScope::CallbackScope() {
  guard.in_callback = 1;
  guard.callbacks = guard.callbacks + 1;
}
CallbackScope::~CallbackScope() { guard.in_callback = 0; }

}  // namespace riskpath::detail
