#pragma once
// The project's one wrapper of NLopt's COBYLA (derivative-free, constraint-following): bounds,
// step, tolerances and limits set in one place, each point evaluated once (COBYLA asks for the
// objective and then the constraints of a point in turn), the run bounded in CPU time where asked
// (cpu_limit.hpp).

#include <tuple>
#include <vector>

#include "riskpath/optimize/optimizer.hpp"

namespace riskpath::detail {

/// What COBYLA minimises: an objective under `constraint_count` inequality constraints, each <= 0
/// where its limit holds.
class CobylaProblem {
 public:
  explicit CobylaProblem(unsigned constraint_count) : constraint_count_(constraint_count) {}
  virtual ~CobylaProblem() = default;
  unsigned constraint_count() const { return constraint_count_; }
  /// The objective at `x`, with the constraint values written to `constraints`. Called once per
  /// distinct point, the start first.
  virtual double evaluate(const std::vector<double>& x, double* constraints) = 0;

 private:
  unsigned constraint_count_;
};

struct CobylaSettings {
  int max_evaluations = 200;  ///< objective calls, >= 1
  double initial_step = 0.02; ///< first trust-region radius, gene units, > 0
  double xtol_rel = 1e-9;     ///< stop when the trust region is below this share of its first radius, > 0
  double max_time_ms = 0.0;   ///< wall-time limit, ms, >= 0; 0 = none
  /// CPU time without an evaluation after which the run is abandoned, ms, >= 0, for five genes
  /// and 26 constraints, times (n / 5)^3 or (n / 5)^2 m / 26 where larger for more
  /// (run_with_cpu_limit: COBYLA can spin inside its trust-region step); 0 = none. Default 10 ms,
  /// thousands of times what COBYLA spends between two evaluations (microseconds, with 26 to 36
  /// margins), so that the limit fires only inside the loop it guards, never in a normal run
  /// however slow its evaluations (a bound on the whole run cut ASan builds short inside NLopt's
  /// malloc, which leaked or deadlocked on its lock).
  double cpu_limit_ms = 10.0;
  /// For cobyla_on_score: the score's margins that are COBYLA's constraints, at least one; its
  /// work per step grows with them. Default all.
  MarginSet margins = MarginSet().set();
};

/// Runs COBYLA from `start` within `bounds`, over y in R^n with x = lower + (upper - lower)
/// (1 - cos y) / 2: every point inside the box, smoothly, and no bound constraints (NLopt's COBYLA
/// would add 2n linear ones beside the problem's). Returns whether it stopped on its tolerance,
/// rather than on a limit, a failure or the CPU bound; the points it visited are what `problem`
/// kept.
bool run_cobyla(CobylaProblem& problem, const Bounds& bounds, const std::vector<double>& start,
                const CobylaSettings& settings);

/// COBYLA on a score function (refine_locally without the check of its parameters, for callers
/// that checked theirs): the objective (for a candidate out of order, one far worse than the
/// start's) under one constraint per margin (each margin is smooth where their maximum is not).
/// Returns the best candidate visited (Deb's rule), the start if none is better, and converged =
/// run_cobyla's answer.
OptimizerResult cobyla_on_score(const ScoreFunction& score, const Bounds& bounds, const std::vector<double>& start,
                                const CobylaSettings& settings);

/// COBYLA towards feasibility: it minimises the largest of the score's margins in
/// `settings.margins`, unconstrained (a search that weighs the objective against the violation can
/// stall just short of a feasible region that this one crosses). Returns the best candidate
/// visited by the score itself (Deb's rule), the start if none is better.
OptimizerResult cobyla_to_feasible(const ScoreFunction& score, const Bounds& bounds, const std::vector<double>& start,
                                   const CobylaSettings& settings);

}  // namespace riskpath::detail
