#include "riskpath/planner.hpp"

#include <algorithm>
#include <chrono>

#include "riskpath/error.hpp"

namespace riskpath {

const char* to_string(Algorithm algorithm) {
  switch (algorithm) {
    case Algorithm::fast: return "fast";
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

void validate(const OptimizerSettings& settings) {
  validate(settings.iga);
  IgaParams global = settings.iga;
  global.population = settings.fast.population;
  global.generations = settings.fast.generations;
  validate(global);
  validate(settings.fast.local);
  validate(IgaParams{.time_budget_ms = settings.time_budget_ms});
}

namespace {

using Clock = std::chrono::steady_clock;

/// The best few distinct feasible candidates an optimiser has scored, best first. The optimiser's
/// score is a fast sampled check; the planner confirms its answer with the exact report and falls
/// back along this list should the fast check have passed a curve the exact one rejects.
class Archive {
 public:
  static constexpr std::size_t capacity = 8;

  void offer(const std::vector<double>& genes, const Score& s) {
    if (!s.feasible()) return;
    if (entries_.size() == capacity && !(s.objective < entries_.back().second)) return;
    for (const auto& e : entries_)
      if (e.first == genes) return;
    const auto at = std::upper_bound(entries_.begin(), entries_.end(), s.objective,
                                     [](double v, const auto& e) { return v < e.second; });
    entries_.insert(at, {genes, s.objective});
    if (entries_.size() > capacity) entries_.pop_back();
  }
  const std::vector<std::pair<std::vector<double>, double>>& entries() const { return entries_; }

 private:
  std::vector<std::pair<std::vector<double>, double>> entries_;
};

double remaining_ms(const OptimizerSettings& settings, Clock::time_point start) {
  if (settings.time_budget_ms <= 0.0) return 0.0;
  const double used = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
  return std::max(1e-3, settings.time_budget_ms - used);
}

OptimizerResult run_fast(const ScoreFunction& score, const Bounds& bounds, const OptimizerSettings& settings,
                         Clock::time_point start) {
  IgaParams global = settings.iga;
  global.population = settings.fast.population;
  global.generations = settings.fast.generations;
  global.time_budget_ms = settings.time_budget_ms;
  OptimizerResult result = run_iga(score, bounds, global);
  if (!result.best_score.feasible() || (settings.time_budget_ms > 0.0 && !result.converged)) return result;
  LocalRefineParams local = settings.fast.local;
  local.max_time_ms = remaining_ms(settings, start);
  const OptimizerResult polished = refine_locally(score, bounds, result.best, local);
  result.evaluations += polished.evaluations;
  if (better(polished.best_score, result.best_score)) {
    result.best = polished.best;
    result.best_score = polished.best_score;
  }
  result.history.push_back({result.best_score.objective, result.best_score.violation, 1});
  result.converged = settings.time_budget_ms <= 0.0 || polished.converged;
  return result;
}

}  // namespace

PlanResult plan(const PlanningProblem& problem, const OptimizerSettings& settings) {
  validate(settings);
  const Fitness fitness(problem);
  const auto start = Clock::now();
  Archive archive;
  const ScoreFunction score = [&fitness, &archive](const std::vector<double>& genes) {
    const Score s = fitness.score(genes);
    archive.offer(genes, s);
    return s;
  };
  PlanResult result;
  switch (settings.algorithm) {
    case Algorithm::fast: result.optimizer = run_fast(score, fitness.bounds(), settings, start); break;
    case Algorithm::iga: {
      IgaParams iga = settings.iga;
      iga.time_budget_ms = settings.time_budget_ms;
      result.optimizer = run_iga(score, fitness.bounds(), iga);
      break;
    }
  }
  // The exact report decides: the optimiser's best, or failing that the next archived candidate.
  result.params = Fitness::to_params(result.optimizer.best);
  result.evaluation = fitness.evaluate(result.params);
  for (const auto& [genes, risk] : archive.entries()) {
    if (result.evaluation.feasible()) break;
    const Evaluation e = fitness.evaluate(Fitness::to_params(genes));
    if (e.feasible()) {
      result.params = Fitness::to_params(genes);
      result.evaluation = e;
    }
  }
  result.runtime_ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
  result.converged = result.optimizer.converged;
  result.status = result.evaluation.feasible() ? PlanStatus::planned : PlanStatus::infeasible;
  for (const Violation& v : result.evaluation.violations) result.reasons.push_back(v.describe());
  return result;
}

}  // namespace riskpath
