#include "riskpath/planner.hpp"

#include <chrono>

#include "riskpath/error.hpp"

namespace riskpath {

const char* to_string(Algorithm algorithm) {
  switch (algorithm) {
    case Algorithm::iga: return "iga";
  }
  return "?";
}

const char* to_string(PlanStatus status) {
  switch (status) {
    case PlanStatus::planned: return "ok";
    case PlanStatus::infeasible: return "infeasible";
  }
  return "?";
}

PlanResult plan(const PlanningProblem& problem, const OptimizerSettings& settings) {
  const Fitness fitness(problem);
  const auto start = std::chrono::steady_clock::now();
  PlanResult result;
  const ScoreFunction score = [&fitness](const std::vector<double>& genes) { return fitness.score(genes); };
  switch (settings.algorithm) {
    case Algorithm::iga: result.optimizer = run_iga(score, fitness.bounds(), settings.iga); break;
  }
  result.params = Fitness::to_params(result.optimizer.best);
  // The optimiser's verdict is re-checked with the full report.
  result.evaluation = fitness.evaluate(result.params);
  result.runtime_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  result.status = result.evaluation.feasible() ? PlanStatus::planned : PlanStatus::infeasible;
  for (const Violation& v : result.evaluation.violations) result.reasons.push_back(v.describe());
  return result;
}

}  // namespace riskpath
