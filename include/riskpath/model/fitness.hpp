#pragma once
// The planning problem's fitness (paper §5.2.2, docs/model.md §5) and the constraint report that says
// which limits a curve breaks and by how much.

#include <memory>
#include <string>
#include <vector>

#include "riskpath/geometry/avoidance_path.hpp"
#include "riskpath/model/margins.hpp"
#include "riskpath/model/problem.hpp"
#include "riskpath/model/risk_field.hpp"
#include "riskpath/optimize/optimizer.hpp"

namespace riskpath {

namespace detail {
class PathScorer;
}

/// A limit a curve breaks: its name, the curve's value and the bound, in the limit's unit.
struct Violation {
  /// "max_curvature" (1/m), "max_heading" (deg), "min_distance" (m), "max_steer_rate" (deg/s),
  /// "ordering" (m), "corridor" (m)
  std::string limit;
  double value = 0.0;  ///< the curve's value
  double bound = 0.0;  ///< the limit it breaks
  /// "min_distance" past several risks: which risk (its index in PlanningProblem::risks), whose
  /// keep-out radius `bound` is; -1 where the problem has one risk.
  int risk = -1;
  std::string describe() const;  ///< one line, e.g. "max_curvature 0.352 > 0.3105 1/m"
};

/// What a curve does against the limits and the risk field.
struct PathMetrics {
  double risk = 0.0;               ///< P_path under the problem's distance convention
  double length_m = 0.0;
  double travel_time_s = 0.0;      ///< length / speed
  double max_curvature = 0.0;      ///< max |k|, 1/m
  double max_lateral_accel_mps2 = 0.0;  ///< v^2 max |k|
  double max_heading_rad = 0.0;    ///< max |theta|
  double min_distance_m = 0.0;     ///< min distance from the path to the risk centre
  /// The fastest the path turns the front wheels at the vehicle's speed, v max |d delta / ds|,
  /// rad/s (docs/model.md §3.4)
  double max_steer_rate_rad_s = 0.0;
};

/// Full evaluation of one candidate: metrics, violated limits, and the GA's ranking score.
struct Evaluation {
  PathMetrics metrics;
  std::vector<Violation> violations;  ///< empty iff feasible
  double violation = 0.0;             ///< graded, dimensionless sum (0 iff feasible)
  bool feasible() const { return violations.empty(); }
  /// The paper's Fit = Fit1 Fit2 Fit3 Fit4 Fit5: the risk when feasible, 0 otherwise.
  double paper_fitness() const { return feasible() ? metrics.risk : 0.0; }
};

/// Wires a problem's curve, limits and risk field into a fitness over the five free variables
/// (x1, x2, x3, x4, h), with the gene bounds an optimiser searches.
class Fitness {
 public:
  explicit Fitness(const PlanningProblem& problem);  ///< validates the problem

  const PlanningProblem& problem() const { return problem_; }
  PathAnchor anchor() const;  ///< anchor_of(problem())
  double max_curvature() const { return k_max_; }  ///< the vehicle's k_max, 1/m

  /// Complete report of one candidate.
  Evaluation evaluate(const AvoidanceParams& params) const;
  /// The optimiser's view of genes (x1, x2, x3, x4, h): risk and graded violation, from one quintic
  /// in Horner form with the extrema refined near their limits (risk to ~1e-12 relative). A
  /// candidate whose inner gaps (x2 - x1, x4 - x3) cross by at most 1e-3 of x5 - x0 is scored as
  /// its curve with the order as part of its violation; one farther out of order ranks behind
  /// every ordered one (violation 1 + its ordering violation).
  Score score(const std::vector<double>& genes) const;
  /// gene_bounds(problem()): x1..x4 in [x0, x5], h within the corridor.
  const Bounds& bounds() const { return bounds_; }

  static AvoidanceParams to_params(const std::vector<double>& genes);
  static std::vector<double> to_genes(const AvoidanceParams& params);

 private:
  PlanningProblem problem_;
  RiskField field_;
  double k_max_;
  Bounds bounds_;
  std::shared_ptr<const detail::PathScorer> scorer_;
};

}  // namespace riskpath
