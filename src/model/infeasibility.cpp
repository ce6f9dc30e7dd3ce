#include "riskpath/model/infeasibility.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/core.h>

#include "riskpath/units.hpp"

namespace riskpath {
namespace {

constexpr double proof_margin = 1e-9;  // a proof only beyond rounding: m, rad or 1/m

}  // namespace

double reach_m(double x_risk_m, double k_max_per_m, double max_heading_rad) {
  const double r = 1.0 / k_max_per_m, half = x_risk_m / 2.0;
  if (half <= r * std::sin(max_heading_rad)) return 2.0 * r * (1.0 - std::cos(std::asin(half / r)));
  return 2.0 * r * (1.0 - std::cos(max_heading_rad)) +
         (x_risk_m - 2.0 * r * std::sin(max_heading_rad)) * std::tan(max_heading_rad);
}

double turn_parallel_m(double heading_rad, double k_max_per_m) { return std::sin(std::abs(heading_rad)) / k_max_per_m; }

std::optional<std::string> start_state_argument(const PlanningProblem& problem) {
  const StartState& s = problem.start_state;
  const double limit = problem.vehicle.max_heading_rad, k_max = max_curvature(problem.vehicle);
  if (std::abs(s.heading_rad) > limit + proof_margin)
    return fmt::format("proven: every path starts with the vehicle's heading, {:.6g} deg from the global path, past "
                       "the heading limit {:.6g} deg", to_deg(s.heading_rad), to_deg(limit));
  if (!problem.road && std::abs(s.curvature) > k_max + proof_margin)
    return fmt::format("proven: every path starts with the vehicle's curvature, {:.6g} 1/m, past k_max {:.6g} 1/m",
                       s.curvature, k_max);
  return std::nullopt;
}

std::optional<std::string> infeasibility_argument(const PlanningProblem& problem) {
  if (std::optional<std::string> start = start_state_argument(problem)) return start;
  const double x = single_risk(problem).position.x, y = single_risk(problem).position.y;
  const double radius = problem.vehicle.radius_m, theta = problem.vehicle.max_heading_rad;
  const double k_max = max_curvature(problem.vehicle);
  const double heading = problem.start_state.heading_rad, turn = turn_parallel_m(heading, k_max);
  if (turn > x + proof_margin)
    return fmt::format("proven: Q1 is parallel to the global path at x_risk {:.6g} m (P4 and P5 at h); from the start "
                       "heading {:.6g} deg no curve within k_max {:.6g} 1/m and below 90 deg turns parallel in less "
                       "than sin|heading| / k_max = {:.6g} m along the global path",
                       x, to_deg(heading), k_max, turn);
  const double reach = reach_m(x, k_max, theta);
  const Bounds bounds = gene_bounds(problem);
  const double lower = bounds.lower[4], upper = bounds.upper[4];
  const auto clears = [&](double lo, double hi) {
    return lo <= hi && (hi > y + radius - proof_margin || lo < y - radius + proof_margin);
  };
  if (clears(std::max(lower, -reach), std::min(upper, reach))) return std::nullopt;
  const std::string clearance = fmt::format(
      "P5 = (x_risk, h) lies on every path, so clearance needs h outside [{:.6g}, {:.6g}] m (y_risk {:.6g} -+ R_V {:.6g})",
      y - radius, y + radius, y, radius);
  if (!clears(lower, upper))
    return fmt::format("proven: {}; every h the corridor allows, [{:.6g}, {:.6g}] m, is inside it", clearance, lower, upper);
  const std::string bound = fmt::format(
      "from heading 0 back to heading 0 within k_max {:.6g} 1/m and {:.6g} deg no curve gets farther aside at x_risk "
      "{:.6g} m than arc-straight-arc, |h| <= {:.6g} m",
      k_max, to_deg(theta), x, reach);
  if (!clears(-reach, reach)) return fmt::format("proven: {}; {}", clearance, bound);
  return fmt::format("proven: {}; {}; together with the corridor [{:.6g}, {:.6g}] m no h is left", clearance, bound,
                     lower, upper);
}

std::optional<std::string> corridor_blocked_argument(const PlanningProblem& problem) {
  if (!problem.corridor) return std::nullopt;
  const Corridor& c = *problem.corridor;
  for (std::size_t i = 0; i < problem.risks.size(); ++i) {
    const RiskPoint& r = problem.risks[i];
    const double s = along_m(problem, r.position), radius = keep_out_m(r, problem.vehicle);
    // The cross-section at s, from d = -right to d = left: a straight segment, inside the circle
    // (convex) where both its ends are.
    const auto at = [&](double d) { return problem.road ? problem.road->to_cartesian(s, d) : Vec2{s, d}; };
    const double far = std::max(distance(at(c.left_m), r.position), distance(at(-c.right_m), r.position));
    if (far < radius - proof_margin)
      return fmt::format("proven: the keep-out circle of risks[{}] (radius {} m) covers the corridor's whole width "
                         "({} m left to {} m right) where the path passes it (s = {:.6g} m): its farthest point there is "
                         "{:.6g} m from the risk centre", i, radius, c.left_m, c.right_m, s, far);
  }
  return std::nullopt;
}

}  // namespace riskpath
