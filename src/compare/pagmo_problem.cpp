#include "riskpath/compare/pagmo_problem.hpp"

#include <algorithm>
#include <cmath>

#include "riskpath/error.hpp"

namespace riskpath {

PagmoProblem::PagmoProblem(const PlanningProblem& problem, ConstraintHandling handling)
    : fitness_(std::make_shared<const Fitness>(problem)), handling_(handling) {
  // A feasible point keeps the vehicle circle clear of the risk (K > 0 for edge, K > R_V for
  // centre distance), so the risk density is below the peak A everywhere on its path. Q1's
  // control polygon has five legs, none longer than the bounding box's diagonal; Q2 mirrors Q1.
  const Bounds& b = fitness_->bounds();
  const double span = b.upper[0] - b.lower[0];
  const double h_max = std::max(std::abs(b.lower[4]), std::abs(b.upper[4]));
  offset_ = single_risk(problem).peak * 2.0 * 5.0 * std::hypot(span, h_max);
}

std::vector<double> PagmoProblem::fitness(const std::vector<double>& genes) const {
  if (!fitness_) throw Error("PagmoProblem: default-constructed, no planning problem to evaluate");
  const Score s = fitness_->score(genes);
  if (handling_ == ConstraintHandling::declared) return {s.feasible() ? s.objective : offset_, s.violation};
  return {s.feasible() ? s.objective : offset_ + penalty_weight() * s.violation};
}

std::pair<std::vector<double>, std::vector<double>> PagmoProblem::get_bounds() const {
  if (!fitness_) return {{0.0}, {1.0}};
  return {fitness_->bounds().lower, fitness_->bounds().upper};
}

}  // namespace riskpath
