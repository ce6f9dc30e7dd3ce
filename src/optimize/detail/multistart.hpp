#pragma once
// run_multistart without the checks of its parameters, for a caller that checked them once at its
// own edge (the planner: validate(OptimizerSettings)), and the search towards feasibility both
// planners run where a search found nothing feasible.

#include <cmath>
#include <cstddef>
#include <vector>

#include "riskpath/optimize/multistart.hpp"

namespace riskpath::detail {

/// A budget of `evaluations` set for the paper's five genes, for n genes: COBYLA spends n + 1
/// evaluations on its first linear model, so budgets grow as (n + 1) / 6.
inline int per_genes(double evaluations, std::size_t n) {
  return static_cast<int>(std::ceil(evaluations * static_cast<double>(n + 1) / 6.0));
}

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
