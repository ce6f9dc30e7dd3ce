#pragma once
// Local searches from several starts with successive halving: every start gets a short COBYLA run,
// the better half of them goes on with more evaluations and a smaller first step, until one is
// left (beside it, in the last round, the best of another group where the caller gives groups),
// which is polished by a few restarted runs if it is feasible, and by more while they still
// improve it. A generic optimiser over a box of genes; where the starts come from is the caller's
// choice.

#include <functional>
#include <tuple>
#include <vector>

#include "riskpath/optimize/optimizer.hpp"

namespace riskpath {

struct MultistartParams {
  int first_evaluations = 40;   ///< COBYLA evaluations per start in the first round, [6, 1000000]; default 40
  double first_step = 1.0;      ///< COBYLA's first step in the first round, gene units, > 0; default 1
  double growth = 1.5;          ///< each later round's evaluations per start, times this (at most 1e6), [1, 10]; default 1.5
  double shrink = 0.5;          ///< each later round's first step, times this, (0, 1]; default 0.5
  int polish_evaluations = 100; ///< the last start's polish, split over polish_restarts runs, [0, 1000000]; default 100
  double polish_step = 0.2;     ///< the polish's first step, gene units, > 0; halved at each restart; default 0.2
  int polish_restarts = 3;      ///< COBYLA runs of the polish, each from the best so far, [1, 100]; default 3
  /// Where the polish still improved the objective by more than `polish_extension_gain` (a share
  /// of it), further runs of 50 evaluations ((n + 1) / 6 times that for n > 5 genes) from the best
  /// so far, each with 5x the polish step,
  /// until one improves it by less or these evaluations are spent, [0, 1000000]; default 300.
  /// Optima on a long ridge of several active limits (far, steep fields) are still moving there.
  int polish_extension_evaluations = 300;
  double polish_extension_gain = 1e-5;  ///< see polish_extension_evaluations, [0, 1]; default 1e-5
  /// Then, along a valley the polish crept down, at most this many pattern moves (Hooke and
  /// Jeeves): a COBYLA run of pattern_move_evaluations from the best extrapolated by its last
  /// step (the best minus where that step began), kept while each improves, [0, 1000]; default 10.
  int pattern_moves = 10;
  int pattern_move_evaluations = 30;  ///< see pattern_moves, [1, 1000000]; default 30
  double max_time_ms = 0.0;     ///< stop after the round that passes this wall time, ms, >= 0; 0 = none
  /// A round's local searches side by side on at most this many threads, [0, 256], 0 = as many
  /// as the machine has; default 1. The result does not depend on it; other than 1, the score is
  /// called from several threads at once.
  unsigned threads = 1;
  /// The score's margins COBYLA follows in the polish, at least one; default all.
  MarginSet margins = MarginSet().set();
  /// Those it follows in the rounds, at least one; default all. Fewer make each step cheaper where
  /// only feasibility is sought.
  MarginSet round_margins = MarginSet().set();
};

/// Throws Error naming the first parameter out of range (as optimizer.*).
void validate(const MultistartParams& params);

/// A candidate's group (e.g. which side of an obstacle its genes pass), for run_multistart.
using GroupFunction = std::function<int(const std::vector<double>&)>;

/// Minimises `score` over `bounds` from `starts` (at least one, each within the bounds). Returns
/// the best candidate found (Deb's rule), one history record per round, and converged = false
/// where the time limit cut it short. Deterministic. With `group`, the last round also runs the
/// best search the halving dropped whose group differs from the survivor's, side by side with it
/// (basins of much the same depth in different groups are told apart only once both converge),
/// and the polish takes the better.
OptimizerResult run_multistart(const ScoreFunction& score, const Bounds& bounds,
                               const std::vector<std::vector<double>>& starts, const MultistartParams& params,
                               const GroupFunction& group = {});

}  // namespace riskpath
