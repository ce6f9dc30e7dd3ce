#pragma once
// The thin planner: problem -> fitness -> optimiser -> path, as a status value.

#include <string>
#include <vector>

#include "riskpath/geometry/avoidance_path.hpp"
#include "riskpath/model/fitness.hpp"
#include "riskpath/model/problem.hpp"
#include "riskpath/optimize/optimizer.hpp"
#include "riskpath/plan/settings.hpp"

namespace riskpath {

enum class PlanStatus {
  planned,     ///< a feasible path was found
  infeasible,  ///< no candidate met every limit; `reasons` says which limits the best one broke
};

struct PlanResult {
  PlanStatus status = PlanStatus::infeasible;
  /// The best candidate: the path when planned; otherwise the closest candidate found, the one
  /// that breaks the limits least (graded violation), whose report says by how much.
  AvoidanceParams params;
  Evaluation evaluation;      ///< its full report
  OptimizerResult optimizer;  ///< history, evaluations, generations
  double runtime_ms = 0.0;    ///< wall time of the optimisation, ms
  bool converged = true;      ///< false if the time budget cut the search short
  /// Why no path was planned (the best candidate's violations), one line each; empty when planned.
  std::vector<std::string> reasons;
  /// Where no path was planned and infeasibility_argument proves that none exists in the paper's
  /// family: its argument ("proven: ..."); the default planner then skips its escalation. Empty
  /// otherwise.
  std::string argument;
};

const char* to_string(PlanStatus status);

/// Plans the avoidance path. Throws Error on a malformed problem or settings.
PlanResult plan(const PlanningProblem& problem, const OptimizerSettings& settings);

}  // namespace riskpath
