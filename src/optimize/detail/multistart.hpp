#pragma once
// run_multistart without the checks of its parameters, for a caller that checked them once at its
// own edge (the planner: validate(OptimizerSettings)).

#include <vector>

#include "riskpath/optimize/multistart.hpp"

namespace riskpath::detail {

/// run_multistart for valid `params` and at least one start.
OptimizerResult multistart(const ScoreFunction& score, const Bounds& bounds,
                           const std::vector<std::vector<double>>& starts, const MultistartParams& params,
                           const GroupFunction& group = {});

}  // namespace riskpath::detail
