#pragma once
// A bound on a call into C code that can loop for ever without calling back: NLopt's COBYLA can
// spin inside its trust-region step (trstlp), beyond its evaluation and time limits, which it
// checks only between evaluations (NLopt issues 118 and 370).

namespace riskpath::detail {

/// Runs body(data) on the calling thread. Should the thread spend `cpu_ms` of CPU time in it
/// without entering a CallbackScope (a loop that makes no progress: each evaluation is a
/// callback), the call is abandoned by siglongjmp, at most 2 x `cpu_ms` after its last callback,
/// and this returns false (the abandoned call's own allocations leak: a few kB, for a call that
/// would never return). Callbacks themselves are never cut short, however long they take, and a
/// call that keeps calling back runs to its end: the bound does not grow with the work asked.
/// Only for C code with no destructors on the stack between here and where it loops; the C++
/// callbacks it makes must each run inside a CallbackScope. Uses one real-time signal
/// (SIGRTMIN + 3), handled on the thread that armed it, and one CPU-time timer per thread. Not
/// re-entrant: a call made inside `body` on the same thread ends the outer call's bound.
bool run_with_cpu_limit(double cpu_ms, void (*body)(void*), void* data);

/// Marks a C++ callback made from inside run_with_cpu_limit: progress, and a stretch the limit
/// never interrupts.
class CallbackScope {
 public:
  CallbackScope();
  ~CallbackScope();
  CallbackScope(const CallbackScope&) = delete;
  CallbackScope& operator=(const CallbackScope&) = delete;
};

}  // namespace riskpath::detail
