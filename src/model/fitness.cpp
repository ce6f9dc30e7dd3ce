#include "riskpath/model/fitness.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "model/detail/path_scorer.hpp"
#include "model/detail/violation.hpp"
#include "riskpath/error.hpp"
#include "riskpath/units.hpp"

namespace riskpath {

std::string Violation::describe() const {
  const double over = 100.0 * (value / bound - 1.0);
  if (limit == "max_curvature")
    return fmt::format("max curvature {:.6g} > {:.6g} 1/m ({:.3g}% over)", value, bound, over);
  if (limit == "max_heading") return fmt::format("max heading {:.6g} > {:.6g} deg ({:.3g} deg over)", value, bound, value - bound);
  if (limit == "max_steer_rate")
    return fmt::format("max steering rate {:.6g} > {:.6g} deg/s ({:.3g}% over)", value, bound, over);
  if (limit == "min_distance" && risk >= 0)
    return fmt::format("min distance to risks[{}] {:.6g} <= its keep-out radius {:.6g} m ({:.3g} m short)", risk, value,
                       bound, bound - value);
  if (limit == "min_distance")
    return fmt::format("min distance to the risk centre {:.6g} <= vehicle radius {:.6g} m ({:.3g} m short)", value,
                       bound, bound - value);
  if (limit == "ordering")
    return fmt::format("control points out of order: x0 < x1 < x2 and x3 < x4 < x5 need every gap > {:.3g} m "
                       "(1e-9 of x5 - x0), smallest gap {:.6g} m", bound, value);
  if (limit == "corridor")
    return fmt::format("lateral offset |h| {:.6g} > corridor {:.6g} m ({:.3g} m over)", value, bound, value - bound);
  return fmt::format("{} {:.6g} breaks {:.6g}", limit, value, bound);
}

Fitness::Fitness(const PlanningProblem& problem)
    : problem_(problem),
      field_((validate(problem), single_risk(problem)), problem.vehicle.radius_m, problem.risk_distance),
      k_max_(riskpath::max_curvature(problem.vehicle)),
      bounds_(gene_bounds(problem)),
      scorer_(std::make_shared<const detail::PathScorer>(detail::ScorerSetup{
          .x_start = 0.0,
          .x_mirror = single_risk(problem).position.x,
          .h_lower = bounds_.lower[4],
          .h_upper = bounds_.upper[4],
          .max_curvature = k_max_,
          .max_heading_rad = problem.vehicle.max_heading_rad,
          .radius_m = problem.vehicle.radius_m,
          .risk = single_risk(problem).position,
          .decay = single_risk(problem).decay,
          .risk_scale = field_.value(single_risk(problem).position),
          .wheelbase_m = problem.vehicle.wheelbase_m,
          .max_steer_change = max_steer_change_per_m(problem.vehicle),
          .start = problem.start_state,
      })) {}

PathAnchor Fitness::anchor() const { return anchor_of(problem_); }


namespace {

// Checks one candidate against every limit with the curve's exact extrema. Fills `metrics` (all
// but the risk), appends the broken limits to `violations`, and returns the graded violation.
double check_limits(const Fitness& fitness, const AvoidancePath& path, PathMetrics& m, std::vector<Violation>& violations) {
  const PlanningProblem& problem = fitness.problem();
  const Vehicle& vehicle = problem.vehicle;
  const AvoidanceParams& p = path.params();
  const PathAnchor a = path.anchor();
  double graded = 0.0;
  const auto broken = [&](const char* limit, double value, double bound) { violations.push_back({limit, value, bound}); };

  // Fit4: x0 < x1 < x2 and x3 < x4 < x5.
  const double gaps[] = {p.x1 - a.x_start, p.x2 - p.x1, p.x4 - p.x3, a.x_mirror - p.x4};
  const double ordering = detail::ordering_violation(gaps, a.x_mirror - a.x_start);
  if (ordering > 0.0)
    broken("ordering", *std::min_element(std::begin(gaps), std::end(gaps)), detail::min_gap_share * (a.x_mirror - a.x_start));
  graded += ordering;

  const Bounds& b = fitness.bounds();
  if (p.h > b.upper[4] || p.h < b.lower[4]) {
    const double bound = p.h > 0 ? b.upper[4] : -b.lower[4];
    broken("corridor", std::abs(p.h), bound);
    graded += std::max(detail::excess(std::abs(p.h), std::max(bound, 1e-9)), detail::boundary_violation);
  }

  m.length_m = path.length();
  m.travel_time_s = m.length_m / vehicle.speed_mps;
  m.max_curvature = path.max_abs_curvature().value;
  m.max_lateral_accel_mps2 = lateral_accel(vehicle, m.max_curvature);
  m.max_heading_rad = path.max_abs_heading().value;
  m.min_distance_m = path.min_distance_to(single_risk(problem).position).value;
  m.max_steer_rate_rad_s = vehicle.speed_mps * path.max_abs_steer_change(vehicle.wheelbase_m).value;

  // Fit1: max |k| <= k_max.
  if (!(m.max_curvature <= fitness.max_curvature())) {
    broken("max_curvature", m.max_curvature, fitness.max_curvature());
    graded += detail::excess(m.max_curvature, fitness.max_curvature());
  }
  // Fit2: max |theta| <= theta_max.
  if (!(m.max_heading_rad <= vehicle.max_heading_rad)) {
    broken("max_heading", to_deg(m.max_heading_rad), to_deg(vehicle.max_heading_rad));
    graded += detail::excess(m.max_heading_rad, vehicle.max_heading_rad);
  }
  // Fit3: every path point farther than R_V from the risk centre.
  if (!(m.min_distance_m > vehicle.radius_m)) {
    broken("min_distance", m.min_distance_m, vehicle.radius_m);
    graded += detail::clearance_violation(m.min_distance_m, vehicle.radius_m);
  }
  // |d delta / dt| <= the steering-rate limit, where the vehicle has one.
  if (vehicle.max_steer_rate_rad_s && !(m.max_steer_rate_rad_s <= *vehicle.max_steer_rate_rad_s)) {
    broken("max_steer_rate", to_deg(m.max_steer_rate_rad_s), to_deg(*vehicle.max_steer_rate_rad_s));
    graded += detail::excess(m.max_steer_rate_rad_s, *vehicle.max_steer_rate_rad_s);
  }
  return graded;
}

}  // namespace

Evaluation Fitness::evaluate(const AvoidanceParams& params) const {
  Evaluation e;
  const AvoidancePath path(anchor(), params);
  e.violation = check_limits(*this, path, e.metrics, e.violations);
  e.metrics.risk = field_.path_risk(path);
  return e;
}

Score Fitness::score(const std::vector<double>& genes) const { return scorer_->score(to_params(genes)); }

AvoidanceParams Fitness::to_params(const std::vector<double>& g) {
  if (g.size() != 5) throw Error(fmt::format("genes: {} values given, the avoidance path has 5 (x1, x2, x3, x4, h)", g.size()));
  return {g[0], g[1], g[2], g[3], g[4]};
}

std::vector<double> Fitness::to_genes(const AvoidanceParams& p) { return {p.x1, p.x2, p.x3, p.x4, p.h}; }

}  // namespace riskpath
