#pragma once
// run_multistart without the checks of its parameters, for a caller that checked them once at its
// own edge (the planner: validate(OptimizerSettings)), and the search towards feasibility both
// planners run where a search found nothing feasible.

#include <vector>

#include "riskpath/optimize/multistart.hpp"

namespace riskpath::detail {

/// run_multistart for valid `params` and at least one start.
OptimizerResult multistart(const ScoreFunction& score, const Bounds& bounds,
                           const std::vector<std::vector<double>>& starts, const MultistartParams& params,
                           const GroupFunction& group = {});

/// Where `result`'s best is not feasible: COBYLA towards feasibility from it (cobyla_to_feasible,
/// the largest of `towards` margins minimised, at most `evaluations`, `local`'s first step and
/// time limit), and from a feasible point so found, the multistart with `local`. A search that
/// weighs the objective against the violation can stall just short of a feasible region that this
/// one crosses. `result` changes only where a feasible candidate turns up (its evaluation count
/// always).
void restore_feasibility(const ScoreFunction& score, const Bounds& bounds, const MultistartParams& local,
                         const MarginSet& towards, int evaluations, OptimizerResult& result);

}  // namespace riskpath::detail
