#include "riskpath/optimize/multistart.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "riskpath/error.hpp"
#include "optimize/detail/cobyla.hpp"
#include "optimize/detail/multistart.hpp"
#include "detail/parallel.hpp"

namespace riskpath {

void validate(const MultistartParams& p) {
  const auto in_range = require_in_range;
  in_range("optimizer.local_evaluations", p.first_evaluations, 6, 1000000);
  require_greater("optimizer.local_step", p.first_step, 0.0);
  in_range("optimizer.local_growth", p.growth, 1.0, 10.0);
  require_greater("optimizer.local_shrink", p.shrink, 0.0);
  in_range("optimizer.local_shrink", p.shrink, 0.0, 1.0);
  in_range("optimizer.polish_evaluations", p.polish_evaluations, 0, 1000000);
  require_greater("optimizer.polish_step", p.polish_step, 0.0);
  in_range("optimizer.polish_restarts", p.polish_restarts, 1, 100);
  in_range("optimizer.polish_extension_evaluations", p.polish_extension_evaluations, 0, 1000000);
  in_range("optimizer.polish_extension_gain", p.polish_extension_gain, 0.0, 1.0);
  in_range("optimizer.pattern_moves", p.pattern_moves, 0, 1000);
  in_range("optimizer.pattern_move_evaluations", p.pattern_move_evaluations, 1, 1000000);
  in_range("optimizer.time_budget_ms", p.max_time_ms, 0.0, 1e9);
  in_range("optimizer.threads", p.threads, 0, 256);
  if (p.margins.none()) throw Error("optimizer.margins: none chosen; COBYLA follows at least one");
  if (p.round_margins.none()) throw Error("optimizer.round_margins: none chosen; COBYLA follows at least one");
}

namespace {

/// Most evaluations of one COBYLA run, however many rounds grow them.
constexpr double max_search_evaluations = 1e6;
/// The polish's extension (MultistartParams::polish_extension_evaluations): evaluations per run
/// for five genes or fewer (per_genes for more), and its first step as a multiple of the polish
/// step (a larger step moves along the ridge; the restarts' halved steps had stalled on it).
constexpr int extension_run_evaluations = 50;
constexpr double extension_step_factor = 5.0;

/// The objective's improvement from `before` to `after`, as a share of |before|.
double gain(double before, double after) { return (before - after) / std::abs(before); }

struct Search {
  std::vector<double> genes;
  Score score;
};

bool by_score(const Search& a, const Search& b) { return better(a.score, b.score); }

/// `to` + (`to` - `from`), within `bounds`: where a step from `from` to `to` goes on.
std::vector<double> extrapolated(const std::vector<double>& from, const std::vector<double>& to, const Bounds& bounds) {
  std::vector<double> x(to.size());
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = std::clamp(2.0 * to[i] - from[i], bounds.lower[i], bounds.upper[i]);
  return x;
}

void absorb(OptimizerResult& into, const OptimizerResult& run) {
  into.evaluations += run.evaluations;
  if (into.best.empty() || better(run.best_score, into.best_score)) {
    into.best = run.best;
    into.best_score = run.best_score;
  }
}

void record(OptimizerResult& result, const std::vector<Search>& pool) {
  const auto feasible = std::count_if(pool.begin(), pool.end(), [](const Search& s) { return s.score.feasible(); });
  result.history.push_back({result.best_score.objective, result.best_score.violation, static_cast<int>(feasible)});
  ++result.generations;
}

}  // namespace

OptimizerResult run_multistart(const ScoreFunction& score, const Bounds& bounds,
                               const std::vector<std::vector<double>>& starts, const MultistartParams& params,
                               const GroupFunction& group) {
  validate(params);
  return detail::multistart(score, bounds, starts, params, group);
}

OptimizerResult detail::multistart(const ScoreFunction& score, const Bounds& bounds,
                                   const std::vector<std::vector<double>>& starts, const MultistartParams& params,
                                   const GroupFunction& group) {
  if (starts.empty()) throw Error("multistart: at least one start is needed");  // (the halving would never end)
  using Clock = std::chrono::steady_clock;
  const auto begin = Clock::now();
  const auto out_of_time = [&] {
    return params.max_time_ms > 0.0 &&
           std::chrono::duration<double, std::milli>(Clock::now() - begin).count() >= params.max_time_ms;
  };
  OptimizerResult result;
  result.generations = -1;  // the first round is generation 0, as the GA's initial population
  std::vector<Search> pool;
  for (const auto& s : starts) pool.push_back({s, {}});
  detail::CobylaSettings local;
  local.max_evaluations = params.first_evaluations;
  local.initial_step = params.first_step;
  local.margins = params.round_margins;
  std::vector<Search> dropped;  // the searches the halving left behind, for `group`
  bool last = false;            // the last round runs with the best of another group beside its survivor
  while (true) {
    std::vector<OptimizerResult> runs(pool.size());
    detail::parallel_for(pool.size(), params.threads,
                         [&](std::size_t i) { runs[i] = detail::cobyla_on_score(score, bounds, pool[i].genes, local); });
    for (std::size_t i = 0; i < pool.size(); ++i) {
      absorb(result, runs[i]);
      pool[i] = {runs[i].best, runs[i].best_score};
    }
    std::stable_sort(pool.begin(), pool.end(), by_score);
    record(result, pool);
    if (pool.size() == 1 || last) break;
    if (out_of_time()) {
      result.converged = false;
      return result;
    }
    const std::size_t kept = (pool.size() + 1) / 2;
    if (group) dropped.insert(dropped.end(), pool.begin() + static_cast<std::ptrdiff_t>(kept), pool.end());
    pool.resize(kept);
    if (kept == 1 && group) {
      const int survivor = group(pool.front().genes);
      const Search* other = nullptr;
      for (const Search& s : dropped)
        if (group(s.genes) != survivor && (other == nullptr || by_score(s, *other))) other = &s;
      if (other != nullptr) {
        pool.push_back(*other);
        last = true;
      }
    }
    local.max_evaluations = static_cast<int>(std::min(std::ceil(local.max_evaluations * params.growth), max_search_evaluations));
    local.initial_step *= params.shrink;
  }
  // The polish: restarted runs from the best so far, each with half the step of the one before;
  // only of a feasible best (from an infeasible one it would polish a miss).
  if (!result.best_score.feasible()) {
    result.converged = !out_of_time();
    return result;
  }
  std::vector<double> step_from = result.best;
  local.initial_step = params.polish_step;
  local.margins = params.margins;
  double before = result.best_score.objective;
  int left = params.polish_evaluations;
  for (int r = 0; r < params.polish_restarts && left > 0; ++r) {
    local.max_evaluations = std::max(1, r + 1 == params.polish_restarts ? left : params.polish_evaluations / params.polish_restarts);
    const OptimizerResult run = detail::cobyla_on_score(score, bounds, result.best, local);
    absorb(result, run);
    left -= static_cast<int>(run.evaluations);
    local.initial_step *= 0.5;
  }
  local.initial_step = extension_step_factor * params.polish_step;
  const int extension_run = std::max(extension_run_evaluations, detail::per_genes(extension_run_evaluations, bounds.dimension()));
  for (int extra = params.polish_extension_evaluations;
       extra > 0 && gain(before, result.best_score.objective) > params.polish_extension_gain;) {
    before = result.best_score.objective;
    local.max_evaluations = std::min(extra, extension_run);
    const OptimizerResult run = detail::cobyla_on_score(score, bounds, result.best, local);
    absorb(result, run);
    extra -= static_cast<int>(run.evaluations);
  }
  local.initial_step = params.polish_step;
  local.max_evaluations = params.pattern_move_evaluations;
  for (int move = 0; move < params.pattern_moves && result.best != step_from; ++move) {
    const double objective = result.best_score.objective;
    std::vector<double> from = result.best;
    absorb(result, detail::cobyla_on_score(score, bounds, extrapolated(step_from, result.best, bounds), local));
    if (!(result.best_score.objective < objective)) break;
    step_from = std::move(from);
  }
  record(result, pool);
  result.converged = !out_of_time();
  return result;
}

void detail::restore_feasibility(const ScoreFunction& score, const Bounds& bounds, const MultistartParams& local,
                                 const MarginSet& towards, int evaluations, OptimizerResult& result) {
  detail::CobylaSettings search;
  search.max_evaluations = evaluations;
  search.initial_step = local.first_step;
  search.margins = towards;
  search.max_time_ms = local.max_time_ms;
  const OptimizerResult restored = detail::cobyla_to_feasible(score, bounds, result.best, search);
  result.evaluations += restored.evaluations;
  if (!restored.best_score.feasible()) return;
  const OptimizerResult run = detail::multistart(score, bounds, {restored.best}, local);
  result.evaluations += run.evaluations;
  result.best = run.best;
  result.best_score = run.best_score;
  result.converged = run.converged;
}

}  // namespace riskpath
