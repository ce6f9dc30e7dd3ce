#pragma once
// How the planner plans: which optimiser, and its parameters (scenario key `optimizer`).

#include "riskpath/optimize/iga.hpp"
#include "riskpath/optimize/multistart.hpp"

namespace riskpath {

enum class Algorithm {
  fast,  ///< the default: Halton samples, then successive-halving COBYLA from the best (this project's)
  iga,   ///< the paper's improved GA exactly as published (§5.2)
};

/// The default planner (this project's, not the paper's): Halton samples of the gene box, then
/// successive-halving COBYLA from the best distinct samples (the best on each side of the risk
/// among them) and a polish of the best (run_multistart); where none of that is feasible, more
/// samples and more starts within `escalation_evaluations` before the planner says "no feasible
/// path".
struct FastParams {
  int samples = 128;               ///< quasi-random candidates scored first, [8, 100000]; default 128
  /// Local searches begun from the best distinct samples, the best on each side of the risk (h
  /// above and below its offset) among them where the corridor leaves room on both, [1, 64];
  /// default 8.
  int starts = 8;
  double local_step_share = 0.05;  ///< COBYLA's first step, share of x5 - x0, (0, 1]; default 0.05
  double polish_step_share = 0.01; ///< the polish's first step, share of x5 - x0, (0, 1]; default 0.01
  /// Rounds, growth, polish (its steps in gene units are set from the shares above).
  MultistartParams local;
  /// Further evaluations spent looking for any feasible path before "no feasible path", in rounds
  /// of 4x the samples and 2x the starts, each start with twice the evaluations, [0, 1e7];
  /// default 15000 (two such rounds).
  int escalation_evaluations = 15000;
  /// Where the corridor leaves room on both sides of the risk: the halving's last round also runs
  /// the best search it dropped on the other side of the risk than the survivor's, side by side
  /// with it (one more search of that round's evaluations; run_multistart's `group`); default
  /// true. settings_for_budget turns it off, so that a budget holds exactly.
  bool last_round_both_sides = true;
  /// Where nothing feasible is found, the escalation's rounds (within escalation_evaluations);
  /// default true. settings_before_chain turns them off where the knot chain plans instead, which
  /// escalates itself; the search towards feasibility after the normal round stays.
  bool escalate = true;
};

/// Which optimiser plans, and its parameters.
struct OptimizerSettings {
  Algorithm algorithm = Algorithm::fast;  ///< default fast
  IgaParams iga;                          ///< Algorithm::iga; seed and operators also for fast
  FastParams fast;                        ///< Algorithm::fast
  /// Anytime planning: return the best feasible path found within this wall time, ms, >= 0;
  /// 0 = none (then the same seed gives a bit-identical result).
  double time_budget_ms = 0.0;
  /// Threads a plan's local searches may run on side by side (the default planner's), [0, 256],
  /// 0 = as many as the machine has (one pool for the process, shared by plans side by side);
  /// default 0. The result does not depend on it.
  unsigned threads = 0;
};

/// Throws Error naming the first setting out of range (as its scenario key, optimizer.*).
void validate(const OptimizerSettings& settings);

/// Switches `settings` to `algorithm` (a command-line or Python override of the scenario's). Where
/// that is the other algorithm, its sizes go back to their defaults (the IGA's population and
/// generations, the fast planner's parameters): a scenario's keys belong to the algorithm it
/// names. The seed and the time budget stay.
void switch_algorithm(OptimizerSettings& settings, Algorithm algorithm);

const char* to_string(Algorithm algorithm);

}  // namespace riskpath
