#pragma once
// The thin planner: problem -> fitness -> optimiser -> path, as a status value.

#include <string>
#include <vector>

#include "riskpath/avoidance_path.hpp"
#include "riskpath/fitness.hpp"
#include "riskpath/iga.hpp"
#include "riskpath/local_refine.hpp"
#include "riskpath/optimizer.hpp"

namespace riskpath {

enum class Algorithm {
  fast,  ///< the default: a short run of the improved GA, then COBYLA from its best (this project's)
  iga,   ///< the paper's improved GA exactly as published (§5.2)
};

/// The default planner's budget; its GA operators, seed and local radius come from `iga`.
struct FastParams {
  int population = 40;            ///< GA stage population, [4, max_iga_population = 5000]; default 40
  int generations = 30;           ///< GA stage generations, [1, 1000000]; default 30
  LocalRefineParams local;        ///< COBYLA stage (default 200 evaluations from a 0.02 m step)
};

/// Which optimiser plans, and its parameters.
struct OptimizerSettings {
  Algorithm algorithm = Algorithm::fast;  ///< default fast
  IgaParams iga;                          ///< Algorithm::iga; seed and operators also for fast
  FastParams fast;                        ///< Algorithm::fast
  /// Anytime planning: return the best feasible path found within this wall time, ms, >= 0;
  /// 0 = none (then the same seed gives a bit-identical result).
  double time_budget_ms = 0.0;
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
  bool converged = true;      ///< false if the time budget cut the search short
  /// Why no path was planned (the best candidate's violations), one line each; empty when planned.
  std::vector<std::string> reasons;
};

/// Throws Error naming the first setting out of range (as its scenario key, optimizer.*).
void validate(const OptimizerSettings& settings);

const char* to_string(Algorithm algorithm);
const char* to_string(PlanStatus status);

/// Plans the avoidance path. Throws Error on a malformed problem or settings.
PlanResult plan(const PlanningProblem& problem, const OptimizerSettings& settings);

}  // namespace riskpath
