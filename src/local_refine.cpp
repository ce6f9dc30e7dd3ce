#include "riskpath/local_refine.hpp"

#include <array>
#include <tuple>

#include <nlopt.hpp>

#include "riskpath/error.hpp"

namespace riskpath {

void validate(const LocalRefineParams& p) {
  require_greater("optimizer.local_evaluations", p.max_evaluations, 0.0);
  if (p.max_evaluations > 1000000) throw_field_error("optimizer.local_evaluations", p.max_evaluations, "must be <= 1000000");
  require_greater("optimizer.local_step_m", p.initial_step, 0.0);
  require_greater("optimizer.local_xtol_rel", p.xtol_rel, 0.0);
  require_at_least("optimizer.time_budget_ms", p.max_time_ms, 0.0);
  if (p.max_time_ms > 1e9) throw_field_error("optimizer.time_budget_ms", p.max_time_ms, "must be <= 1e9");
}

namespace {

struct Search {
  const ScoreFunction* score;
  OptimizerResult* result;
  double worst_objective;  // stands in for the objective where the score has none (out of order)
  std::vector<double> last_x;
  Score last;
};

// COBYLA asks for the objective, then the constraint, at the same point: score it once.
const Score& score_at(Search& search, const std::vector<double>& x) {
  if (x != search.last_x) {
    search.last_x = x;
    search.last = (*search.score)(x);
    ++search.result->evaluations;
  }
  return search.last;
}

double objective(const std::vector<double>& x, std::vector<double>&, void* data) {
  auto& search = *static_cast<Search*>(data);
  const Score s = score_at(search, x);
  if (better(s, search.result->best_score)) {
    search.result->best = x;
    search.result->best_score = s;
  }
  return s.violation >= 1.0 ? search.worst_objective : s.objective;
}

struct Constraint {
  Search* search;
  std::size_t index;  // into Score::margins
};

double constraint(const std::vector<double>& x, std::vector<double>&, void* data) {
  const auto& c = *static_cast<Constraint*>(data);
  return score_at(*c.search, x).margins[c.index];
}

}  // namespace

OptimizerResult refine_locally(const ScoreFunction& score, const Bounds& bounds, const std::vector<double>& start,
                               const LocalRefineParams& params) {
  validate(params);
  OptimizerResult result;
  result.best = start;
  result.best_score = score(start);
  result.evaluations = 1;
  Search search{&score, &result, 10.0 * std::abs(result.best_score.objective) + 1.0, start, result.best_score};
  nlopt::opt opt(nlopt::LN_COBYLA, static_cast<unsigned>(bounds.dimension()));
  opt.set_lower_bounds(bounds.lower);
  opt.set_upper_bounds(bounds.upper);
  opt.set_min_objective(objective, &search);
  // One constraint per limit: each margin is smooth where the maximum of them is not.
  std::array<Constraint, std::tuple_size_v<decltype(Score::margins)>> constraints;
  for (std::size_t i = 0; i < constraints.size(); ++i) {
    constraints[i] = {&search, i};
    opt.add_inequality_constraint(constraint, &constraints[i], 0.0);
  }
  opt.set_maxeval(params.max_evaluations);
  opt.set_xtol_rel(params.xtol_rel);
  opt.set_initial_step(std::vector<double>(bounds.dimension(), params.initial_step));
  if (params.max_time_ms > 0.0) opt.set_maxtime(params.max_time_ms / 1000.0);
  std::vector<double> x = start;
  double value = 0.0;
  nlopt::result status = nlopt::FAILURE;
  try {
    status = opt.optimize(x, value);
  } catch (const std::exception&) {
    // NLopt throws on roundoff-limited or forced stops; the best point seen is kept.
  }
  result.converged = status == nlopt::XTOL_REACHED || status == nlopt::FTOL_REACHED || status == nlopt::SUCCESS;
  return result;
}

}  // namespace riskpath
