#pragma once
// The thin planner: problem -> fitness -> optimiser -> path, as a status value.

#include <string>
#include <vector>

#include "riskpath/avoidance_path.hpp"
#include "riskpath/fitness.hpp"
#include "riskpath/iga.hpp"
#include "riskpath/optimizer.hpp"

namespace riskpath {

enum class Algorithm {
  iga,  ///< the paper's improved GA exactly as published (§5.2)
};

/// Which optimiser plans, and its parameters.
struct OptimizerSettings {
  Algorithm algorithm = Algorithm::iga;  ///< default iga
  IgaParams iga;                         ///< used by Algorithm::iga
};

enum class PlanStatus {
  planned,     ///< a feasible path was found
  infeasible,  ///< no candidate met every limit; `reasons` says which limits the best one broke
};

struct PlanResult {
  PlanStatus status = PlanStatus::infeasible;
  AvoidanceParams params;     ///< the best candidate (a path only when planned)
  Evaluation evaluation;      ///< its full report
  OptimizerResult optimizer;  ///< history, evaluations, generations
  double runtime_ms = 0.0;    ///< wall time of the optimisation, ms
  /// Why no path was planned (the best candidate's violations), one line each; empty when planned.
  std::vector<std::string> reasons;
};

const char* to_string(Algorithm algorithm);
const char* to_string(PlanStatus status);

/// Plans the avoidance path. Throws Error on a malformed problem or settings.
PlanResult plan(const PlanningProblem& problem, const OptimizerSettings& settings);

}  // namespace riskpath
