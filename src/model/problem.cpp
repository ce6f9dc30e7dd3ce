#include "riskpath/model/problem.hpp"

#include <cmath>
#include <string>
#include <numbers>

#include <fmt/format.h>

#include "riskpath/error.hpp"
#include "riskpath/units.hpp"

namespace riskpath {
namespace {

// Caps of validate(PlanningProblem) (docs/reliability.md).
constexpr double max_coordinate_m = 1e6;
constexpr double max_risk_peak = 1e100;
constexpr double max_decay_radius = 300.0;
constexpr double max_curvature_limit = 1e6;
// A turning radius beyond the 1000 km frame is no curvature limit; below this, limits on curves
// with subnormal offsets could not be checked (fuzz_evaluate: k_max = 4e-319).
constexpr double min_curvature_limit = 1.0 / max_coordinate_m;

}  // namespace

namespace {

/// Throws Error("<field> = <value>: must be within +-hi (why)") where |value| > hi.
void at_most(const std::string& field, double value, double hi, const char* why) {
  if (!(std::abs(value) <= hi)) throw_field_error(field, value, fmt::format("must be within +-{:g} ({})", hi, why));
}

/// One risk's checks (`at`: its field name, risks[i]); `radius` its keep-out radius, `start` the
/// start of the path.
void validate_risk(const RiskPoint& risk, const std::string& at, double radius, Vec2 start, double along) {
  const Vec2 r = risk.position;
  require_finite(at + ".position.x", r.x);
  require_finite(at + ".position.y", r.y);
  require_greater(at + ".peak", risk.peak, 0.0);
  require_greater(at + ".decay", risk.decay, 0.0);
  if (risk.radius_m) require_greater(at + ".radius_m", *risk.radius_m, 0.0);
  // Bounds that keep every quantity of the model finite (issue #7, docs/reliability.md): a
  // 1000 km frame, and a risk scale A exp(alpha R) far from overflow.
  at_most(at + ".position.x", r.x, max_coordinate_m, "m, path frame");
  at_most(at + ".position.y", r.y, max_coordinate_m, "m, path frame");
  at_most(at + ".peak", risk.peak, max_risk_peak, "the field's amplitude");
  if (risk.radius_m) at_most(at + ".radius_m", *risk.radius_m, max_coordinate_m, "m");
  if (!(risk.decay * radius <= max_decay_radius)) {
    throw Error(fmt::format("{}.decay = {} with keep-out radius {} m: decay x radius = {:g} must be <= {:g} (the "
                            "field would overflow)", at, risk.decay, radius, risk.decay * radius, max_decay_radius));
  }
  if (!(along > 0.0)) {
    throw Error(fmt::format("{}.position = ({}, {}) m in the path frame: the risk must lie ahead of the start "
                            "along the global path (x > 0, or s > 0 along a road that bends)", at, r.x, r.y));
  }
  const double from_start = distance(r, start);
  if (from_start <= radius) {
    throw Error(fmt::format("{}.position = ({}, {}) m: the start is {:.3f} m from the risk centre, inside the "
                            "vehicle circle (keep-out radius {} m)", at, r.x, r.y, from_start, radius));
  }
}

}  // namespace

void validate(const PlanningProblem& problem) {
  validate(problem.vehicle);
  if (problem.risks.empty()) throw Error("risks: none given; at least one is needed");
  if (problem.corridor) {
    require_at_least("corridor.left_m", problem.corridor->left_m, 0.0);
    require_at_least("corridor.right_m", problem.corridor->right_m, 0.0);
    at_most("corridor.left_m", problem.corridor->left_m, max_coordinate_m, "m");
    at_most("corridor.right_m", problem.corridor->right_m, max_coordinate_m, "m");
  }
  at_most("vehicle.radius_m", problem.vehicle.radius_m, max_coordinate_m, "m");
  at_most("vehicle.wheelbase_m", problem.vehicle.wheelbase_m, max_coordinate_m, "m");
  const double k_max = max_curvature(problem.vehicle);
  if (!(k_max >= min_curvature_limit && k_max <= max_curvature_limit)) {
    throw Error(fmt::format("vehicle: the curvature limit k_max = {} 1/m (max_curvature, or from wheelbase_m, "
                            "max_steer, max_lateral_accel and speed_mps) must be within [{:g}, {:g}]", k_max,
                            min_curvature_limit, max_curvature_limit));
  }
  const StartState& s = problem.start_state;
  require_finite("start_state.offset_m", s.offset_m);
  at_most("start_state.offset_m", s.offset_m, max_coordinate_m, "m, path frame");
  require_open_interval("start_state.heading_rad", s.heading_rad, -std::numbers::pi / 2, std::numbers::pi / 2);
  require_finite("start_state.curvature", s.curvature);
  at_most("start_state.curvature", s.curvature, max_curvature_limit, "1/m");
  for (std::size_t i = 0; i < problem.risks.size(); ++i) {
    const RiskPoint& risk = problem.risks[i];
    validate_risk(risk, fmt::format("risks[{}]", i), keep_out_m(risk, problem.vehicle), {0.0, s.offset_m},
                  along_m(problem, risk.position));
  }
  const double theta = problem.vehicle.max_heading_rad;
  // Within the heading limit a path from the start on a straight global path stays in the cone
  // |y| <= x tan(theta); a keep-out circle that meets both of its edges cuts it, and no path passes.
  const auto blocks_the_cone = [&](const RiskPoint& risk, double radius) {
    return !(risk.position.x * std::sin(theta) + std::abs(risk.position.y) * std::cos(theta) > radius);
  };
  const auto too_close = [&](std::size_t i, double radius) {
    const Vec2 r = problem.risks[i].position;
    return Error(fmt::format("risks[{}].position = ({}, {}) m: too close to avoid; within the heading limit of {} deg "
                             "no path can keep the vehicle circle clear of the risk centre (keep-out radius {} m)",
                             i, r.x, r.y, to_deg(theta), radius));
  };
  if (problem.road) {  // room past the last risk to rejoin the road
    double last = 0.0;
    for (const RiskPoint& r : problem.risks) last = std::max(last, along_m(problem, r.position));
    if (!(problem.road->end_s() - last > 1e-9 * last))
      throw Error(fmt::format("global_path: ends {:.3g} m past the last risk (s = {:.6g} m); the path needs room to rejoin it",
                              problem.road->end_s() - last, last));
  }
  if (needs_chain(problem)) {  // the knot chain (docs/model.md §12, §13)
    for (std::size_t i = 0; i < problem.risks.size() && !problem.road && s.on_global_path(); ++i) {
      const double radius = keep_out_m(problem.risks[i], problem.vehicle);
      if (blocks_the_cone(problem.risks[i], radius)) throw too_close(i, radius);
    }
    return;
  }
  if (!s.on_global_path()) return;  // off the global path the tent below does not apply
  // The paper's path stays under the tent y <= min(x, 2 x_r - x) tan(theta_max) (and over its
  // mirror); the cone above is its first half.
  if (blocks_the_cone(problem.risks.front(), problem.vehicle.radius_m)) throw too_close(0, problem.vehicle.radius_m);
}

double keep_out_m(const RiskPoint& risk, const Vehicle& vehicle) { return risk.radius_m.value_or(vehicle.radius_m); }

const RiskPoint& single_risk(const PlanningProblem& problem) {
  if (problem.risks.size() != 1)
    throw Error(fmt::format("risks: {} given; the paper's planner avoids exactly one (plan_chain plans past several, "
                            "docs/model.md §12)", problem.risks.size()));
  if (problem.risks.front().radius_m)
    throw_field_error("risks[0].radius_m", *problem.risks.front().radius_m,
                      "the paper's planner keeps the vehicle's radius_m from its one risk; plan_chain honours a risk's own");
  if (problem.road) throw Error("global_path: the paper's planner runs along a straight global path; plan_chain follows a road that bends");
  return problem.risks.front();
}

Bounds gene_bounds(const PlanningProblem& problem) {
  const PathAnchor a = anchor_of(problem);
  Corridor c;
  if (problem.corridor) {
    c = *problem.corridor;
  } else {
    c.left_m = c.right_m = (a.x_mirror - a.x_start) * std::tan(problem.vehicle.max_heading_rad);
  }
  return {{a.x_start, a.x_start, a.x_start, a.x_start, -c.right_m}, {a.x_mirror, a.x_mirror, a.x_mirror, a.x_mirror, c.left_m}};
}

}  // namespace riskpath
