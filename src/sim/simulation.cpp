#include "riskpath/sim/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <utility>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "detail/random.hpp"
#include "riskpath/error.hpp"

namespace riskpath {
namespace {

constexpr double rad_to_deg = 180.0 / std::numbers::pi;
/// Spacing of the waypoints the tracker follows along an avoidance path, m.
constexpr double route_spacing_m = 0.02;
/// The sensor sees a risk at exactly its range despite rounding in the driven distance, m.
constexpr double detection_tolerance_m = 1e-6;

/// Gaussian noise in the plane (Box-Muller, both branches), from the project's seeded generator.
class Noise {
 public:
  Noise(std::uint64_t seed, double sigma) : random_(seed), sigma_(sigma) {}
  Vec2 draw() {
    if (sigma_ == 0.0) return {};
    const double radius = sigma_ * std::sqrt(-2.0 * std::log(1.0 - random_.uniform()));
    const double angle = 2.0 * std::numbers::pi * random_.uniform();
    return {radius * std::cos(angle), radius * std::sin(angle)};
  }

 private:
  detail::Random random_;
  double sigma_;
};

/// A route to drive and which stretch of it is an avoidance path.
struct ActiveRoute {
  PurePursuitTracker tracker;
  int plan = -1;               ///< index of the plan whose avoidance path it holds; -1: the global path only
  double s_begin = 0.0;        ///< arc length of P0 on the route, m
  double s_end = 0.0;          ///< arc length of P10, m
  double x_end = 0.0;          ///< abscissa of P10, m, path frame
};

/// Where routes run: the global path from behind the vehicle's start to beyond where it can get.
struct Track {
  const SimulationSettings& settings;
  double wheelbase_m;
  double x_back;  ///< the routes' first point, m, behind the vehicle's start
  double x_far;   ///< the global path's last point, m, beyond the farthest the vehicle can drive

  Track(const SimulationSettings& s, const Vehicle& vehicle)
      : settings(s),
        wheelbase_m(vehicle.wheelbase_m),
        x_back(-s.start_before_m - 1.0),
        x_far(-s.start_before_m + vehicle.speed_mps * s.duration_s + s.pure_pursuit.lookahead_m + 1.0) {}

  ActiveRoute global(Vec2 position) const {
    return {PurePursuitTracker(Route({{x_back, 0.0}, {x_far, 0.0}}), settings.pure_pursuit, wheelbase_m, position)};
  }

  /// The global path up to P0 = (x0, 0), the avoidance path, the global path on from P10.
  ActiveRoute avoidance(double x0, const PlanningProblem& problem, const AvoidanceParams& params, int plan,
                        Vec2 position) const {
    const AvoidancePath path = path_of(problem, params);
    // Behind P0 the route runs back along the start tangent (on the global path: along it).
    const StartState& start = problem.start_state;
    const Vec2 p0{x0, start.offset_m};
    std::vector<Vec2> points{p0 - (x0 - x_back) * Vec2{std::cos(start.heading_rad), std::sin(start.heading_rad)}};
    for (const PathSample& p : path.sample(route_spacing_m)) points.push_back(p.position + Vec2{x0, 0.0});
    const double x_end = points.back().x;
    points.push_back({std::max(x_far, x_end + settings.run_out_m + settings.pure_pursuit.lookahead_m + 1.0), 0.0});
    return {PurePursuitTracker(Route(points), settings.pure_pursuit, wheelbase_m, position), plan, x0 - x_back,
            x0 - x_back + path.length(), x_end};
  }
};

/// An estimate waiting for its latency to pass.
struct Request {
  ReplanTrigger trigger;
  double requested_t_s;
  double due_t_s;
  Vec2 estimate;
};

/// The sensor's side of the loop: detection, the reports (each with its noise) and the estimates
/// waiting for the planning latency.
class Reports {
 public:
  Reports(const SimulationSetup& setup, double range_m)
      : updates_(setup.risk_updates), noise_(setup.sensor.seed, setup.sensor.noise_m), truth_(single_risk(setup.problem).position),
        range_m_(range_m), latency_s_(setup.settings.planning_latency_s) {
    std::stable_sort(updates_.begin(), updates_.end(),
                     [](const RiskUpdate& a, const RiskUpdate& b) { return a.t_s < b.t_s; });
  }

  /// Detection at `t` (once the vehicle at `position` is within range), then every report due.
  /// Returns whether the risk was detected at this step.
  bool sense(double t, Vec2 position) {
    bool detected_now = false;
    if (!detected_) {
      if (!(distance(position, truth_) <= range_m_ + detection_tolerance_m)) return false;
      detected_ = detected_now = true;
      Vec2 reported = truth_;
      for (; next_update_ < updates_.size() && updates_[next_update_].t_s <= t; ++next_update_)
        reported = updates_[next_update_].position;
      request(ReplanTrigger::detection, t, reported);
    }
    for (; next_update_ < updates_.size() && updates_[next_update_].t_s <= t; ++next_update_)
      request(ReplanTrigger::update, t, updates_[next_update_].position);
    return detected_now;
  }

  std::deque<Request>& pending() { return pending_; }
  const std::deque<Request>& pending() const { return pending_; }

 private:
  void request(ReplanTrigger trigger, double t, Vec2 reported) {
    pending_.push_back({trigger, t, t + latency_s_, reported + noise_.draw()});
  }

  std::vector<RiskUpdate> updates_;
  Noise noise_;
  Vec2 truth_;
  double range_m_;
  double latency_s_;
  std::size_t next_update_ = 0;
  std::deque<Request> pending_;
  bool detected_ = false;
};

/// Closest approach, tracking error, steering and lateral acceleration over the trace.
void summarise_trace(const std::vector<TraceSample>& trace, SimulationSummary& s) {
  s.min_distance_m = trace.front().distance_m;
  for (std::size_t i = 0; i < trace.size(); ++i) {
    const TraceSample& a = trace[i];
    if (a.distance_m < s.min_distance_m) {
      s.min_distance_m = a.distance_m;
      s.min_distance_t_s = a.t_s;
    }
    s.max_cross_track_m = std::max(s.max_cross_track_m, std::abs(a.cross_track_m));
    s.max_steer_rad = std::max(s.max_steer_rad, std::abs(a.state.steer));
    s.max_lateral_accel_mps2 = std::max(s.max_lateral_accel_mps2, a.lateral_accel_mps2);
    if (i > 0) {
      const double rate = std::abs(a.state.steer - trace[i - 1].state.steer) / (a.t_s - trace[i - 1].t_s);
      s.max_steer_rate_rad_s = std::max(s.max_steer_rate_rad_s, rate);
    }
  }
  s.end_t_s = trace.back().t_s;
}

/// The limits against what was used and planned, and the planner's time.
void summarise_plans(const std::vector<ReplanRecord>& plans, const Vehicle& vehicle, SimulationSummary& s) {
  s.clear = s.min_distance_m > vehicle.radius_m;
  s.lateral_accel_limit_mps2 = vehicle.max_lateral_accel_mps2;
  s.lateral_accel_excess_mps2 = std::max(0.0, s.max_lateral_accel_mps2 - s.lateral_accel_limit_mps2);
  s.within_lateral_accel_limit = s.lateral_accel_excess_mps2 == 0.0;
  s.planner_lateral_accel_limit_mps2 = lateral_accel(vehicle, max_curvature(vehicle));
  for (const ReplanRecord& r : plans) {
    if (!r.plan) continue;
    s.max_planning_ms = std::max(s.max_planning_ms, r.plan->runtime_ms);
    s.total_planning_ms += r.plan->runtime_ms;
    if (r.action == ReplanAction::planned)
      s.planned_max_lateral_accel_mps2 =
          std::max(s.planned_max_lateral_accel_mps2, r.plan->evaluation.metrics.max_lateral_accel_mps2);
  }
}

/// How the run ended: where the vehicle left the avoidance path, whether it settled back on the
/// global path, and the outcome.
void summarise_end(const std::vector<TraceSample>& trace, const ActiveRoute& route, const SimulationSettings& settings,
                   bool braking, bool cut_off, SimulationSummary& s) {
  const auto aligned = [&settings](const TraceSample& a) {
    return std::abs(a.state.position.y) <= settings.rejoin_tolerance_m &&
           std::abs(std::remainder(a.state.heading, 2.0 * std::numbers::pi)) <= settings.rejoin_heading_rad;
  };
  if (route.plan >= 0 && trace.back().state.position.x >= route.x_end) {
    const auto at_end = std::find_if(trace.begin(), trace.end(), [&route](const TraceSample& a) {
      return a.state.position.x >= route.x_end;
    });
    s.offset_at_path_end_m = at_end->state.position.y;
    s.heading_at_path_end_rad = std::remainder(at_end->state.heading, 2.0 * std::numbers::pi);
    auto settled = trace.end();
    while (settled != trace.begin() && aligned(*(settled - 1))) --settled;
    if (settled != trace.end()) s.settled_after_m = std::max(0.0, settled->state.position.x - route.x_end);
    s.rejoined = !braking && s.settled_after_m.has_value();
  }
  if (!s.clear) {
    s.outcome = Outcome::collision;
  } else if (braking) {
    s.outcome = Outcome::stopped;
  } else if (cut_off) {
    s.outcome = Outcome::cut_off;
  } else if (route.plan >= 0) {
    s.outcome = s.rejoined ? Outcome::rejoined : Outcome::not_rejoined;
  } else {
    s.outcome = aligned(trace.back()) ? Outcome::stayed_on_global : Outcome::not_rejoined;
  }
}

/// The loop of paper Figure 2: sense, decide on each estimate that falls due, follow, record, step.
class Loop {
 public:
  explicit Loop(const SimulationSetup& setup)
      : setup_(setup),
        settings_(setup.settings),
        vehicle_(setup.problem.vehicle),
        truth_(single_risk(setup.problem).position),
        limits_{vehicle_.wheelbase_m, vehicle_.max_steer_rad, settings_.max_steer_rate_rad_s},
        track_(settings_, vehicle_),
        reports_(setup, setup.sensor.range_m.value_or(norm(truth_))),
        state_{{-settings_.start_before_m, 0.0}, 0.0, vehicle_.speed_mps, 0.0},
        route_(track_.global(state_.position)) {
    result_.sensor_range_m = setup.sensor.range_m.value_or(norm(truth_));
  }

  SimulationResult run() {
    std::deque<Request>& pending = reports_.pending();
    for (long k = 0;; ++k) {
      const double t = static_cast<double>(k) * settings_.dt_s;
      if (reports_.sense(t, state_.position)) result_.summary.detection_t_s = t;
      while (!pending.empty() && pending.front().due_t_s <= t + 1e-9 * settings_.dt_s) {
        decide(pending.front(), t);
        pending.pop_front();
      }
      const PurePursuitTracker::Command command = route_.tracker.update(state_);
      record(t, command);
      if (finished(t)) {
        cut_off_ = !(braking_ && state_.speed == 0.0) && !reached_end();
        break;
      }
      state_ = step(state_, limits_, command.steer, braking_ ? -settings_.brake_decel_mps2 : 0.0, settings_.dt_s);
    }
    summarise_trace(result_.trace, result_.summary);
    summarise_plans(result_.plans, vehicle_, result_.summary);
    summarise_end(result_.trace, route_, settings_, braking_, cut_off_, result_.summary);
    return std::move(result_);
  }

 private:
  /// What to do with a new estimate (see docs/simulation.md, "Replanning"):
  /// 1. behind the vehicle: nothing to avoid;
  /// 2. plan a new path from the vehicle's state: its offset from the global path, its heading
  ///    and the curvature of its steering angle (start_state, docs/model.md §2.5);
  /// 3. if no feasible path exists from there: keep the current route if what is left of it
  ///    clears the estimate by R_V plus the margin;
  /// 4. otherwise brake to a standstill along the current route and say so.
  void decide(const Request& request, double t) {
    ReplanRecord record;
    record.trigger = request.trigger;
    record.requested_t_s = request.requested_t_s;
    record.t_s = t;
    record.state = state_;
    record.estimate = request.estimate;
    const double heading = std::remainder(state_.heading, 2.0 * std::numbers::pi);
    record.on_global_path = std::abs(state_.position.y) <= settings_.replan_offset_m &&
                            std::abs(heading) <= settings_.replan_heading_rad;
    if (!(request.estimate.x > state_.position.x)) {
      record.action = ReplanAction::passed;
      record.reason = "the estimate is behind the vehicle";
    } else {
      replan(record, heading);
      if (record.action != ReplanAction::planned) keep_or_stop(record);
    }
    result_.plans.push_back(std::move(record));
  }

  /// Step 2: a new avoidance path from the vehicle's state (`heading`: relative to the global
  /// path, rad), for the estimate. The steering's curvature is held within k_max, which a plan
  /// cannot start beyond (the tracker may have asked for a little more).
  void replan(ReplanRecord& record, double heading) {
    record.x_start = state_.position.x;
    PlanningProblem problem = setup_.problem;
    problem.risks.front().position = record.estimate - Vec2{record.x_start, 0.0};
    problem.vehicle.radius_m = clearance_needed();
    const double k_max = max_curvature(problem.vehicle);
    problem.start_state = {state_.position.y, heading,
                           std::clamp(bicycle_curvature(state_.steer, vehicle_.wheelbase_m), -k_max, k_max)};
    record.start = problem.start_state;
    try {
      PlanResult planned = plan(problem, setup_.optimizer);
      ++result_.summary.plans_made;
      if (planned.status == PlanStatus::planned) {
        route_ = track_.avoidance(record.x_start, problem, planned.params, static_cast<int>(result_.plans.size()),
                                  state_.position);
        record.action = ReplanAction::planned;
      } else {
        record.reason = fmt::format("no feasible path: {}", fmt::join(planned.reasons, "; "));
      }
      record.plan = std::move(planned);
    } catch (const Error& e) {
      record.reason = fmt::format("not plannable: {}", e.what());
    }
  }

  /// Steps 3 and 4: keep the route if what is left of it clears the estimate, else brake.
  void keep_or_stop(ReplanRecord& record) {
    const double needed = clearance_needed();
    const double clearance = route_.tracker.route().min_distance_after(record.estimate, route_.tracker.progress());
    const bool clears = clearance > needed;
    record.action = clears ? ReplanAction::kept : ReplanAction::stop;
    record.reason += fmt::format("{}the current route passes {:.3f} m from the estimate ({} R_V + margin {:.3f} m){}",
                                 record.reason.empty() ? "" : "; ", clearance, clears ? ">" : "<=", needed,
                                 clears ? "" : ": emergency stop");
    if (!clears) braking_ = true;
  }

  double clearance_needed() const { return vehicle_.radius_m + settings_.clearance_margin_m; }

  void record(double t, const PurePursuitTracker::Command& command) {
    TraceSample sample;
    sample.t_s = t;
    sample.state = state_;
    sample.distance_m = distance(state_.position, truth_);
    sample.cross_track_m = command.projection.cross_track;
    const double s = command.projection.s;
    if (route_.plan >= 0 && s >= route_.s_begin && s <= route_.s_end) sample.plan = route_.plan;
    sample.lateral_accel_mps2 =
        state_.speed * state_.speed * std::abs(bicycle_curvature(state_.steer, vehicle_.wheelbase_m));
    sample.braking = braking_;
    result_.trace.push_back(sample);
  }

  /// Past the risk (and the avoidance path's end) by run_out_m with no estimate pending.
  bool reached_end() const {
    const double x_end = std::max(truth_.x, route_.plan >= 0 ? route_.x_end : truth_.x) + settings_.run_out_m;
    return reports_.pending().empty() && state_.position.x >= x_end;
  }

  bool finished(double t) const {
    if (braking_ && state_.speed == 0.0) return true;
    if (t + 0.5 * settings_.dt_s >= settings_.duration_s) return true;
    return reached_end();
  }

  const SimulationSetup& setup_;
  const SimulationSettings& settings_;
  const Vehicle& vehicle_;
  Vec2 truth_;
  BicycleLimits limits_;
  Track track_;
  Reports reports_;
  BicycleState state_;
  ActiveRoute route_;
  bool braking_ = false;
  bool cut_off_ = false;
  SimulationResult result_;
};

}  // namespace

void validate(const Sensor& sensor) {
  if (sensor.range_m) require_greater("sensor.range_m", *sensor.range_m, 0.0);
  require_at_least("sensor.noise_m", sensor.noise_m, 0.0);
}

void validate(const SimulationSettings& s) {
  require_greater("simulation.dt_s", s.dt_s, 0.0);
  if (s.dt_s > 1.0) throw_field_error("simulation.dt_s", s.dt_s, "must be <= 1");
  require_greater("simulation.duration_s", s.duration_s, 0.0);
  if (!(s.duration_s / s.dt_s <= max_simulation_steps)) {
    throw_field_error("simulation.duration_s", s.duration_s,
                      fmt::format("with dt_s = {} s that is {:.3g} steps, more than {:.0f}", s.dt_s, s.duration_s / s.dt_s,
                                  max_simulation_steps));
  }
  const auto require_distance = [](std::string_view field, double value) {
    if (value > max_simulation_distance_m) throw_field_error(field, value, fmt::format("must be <= {:.0e} m", max_simulation_distance_m));
  };
  require_at_least("simulation.start_before_m", s.start_before_m, 0.0);
  require_distance("simulation.start_before_m", s.start_before_m);
  validate(s.pure_pursuit);
  require_distance("simulation.lookahead_m", s.pure_pursuit.lookahead_m);
  require_greater("simulation.max_steer_rate_rad_s", s.max_steer_rate_rad_s, 0.0);
  require_at_least("simulation.planning_latency_s", s.planning_latency_s, 0.0);
  require_at_least("simulation.clearance_margin_m", s.clearance_margin_m, 0.0);
  require_at_least("simulation.replan_offset_m", s.replan_offset_m, 0.0);
  require_at_least("simulation.replan_heading_rad", s.replan_heading_rad, 0.0);
  if (!(s.replan_heading_rad < std::numbers::pi / 2))
    throw_field_error("simulation.replan_heading_rad", s.replan_heading_rad, "must be < pi/2");
  require_greater("simulation.rejoin_tolerance_m", s.rejoin_tolerance_m, 0.0);
  require_greater("simulation.rejoin_heading_rad", s.rejoin_heading_rad, 0.0);
  require_greater("simulation.brake_decel_mps2", s.brake_decel_mps2, 0.0);
  require_greater("simulation.run_out_m", s.run_out_m, 0.0);
  require_distance("simulation.run_out_m", s.run_out_m);
  require_distance("simulation.clearance_margin_m", s.clearance_margin_m);
  require_distance("simulation.replan_offset_m", s.replan_offset_m);
  require_distance("simulation.rejoin_tolerance_m", s.rejoin_tolerance_m);
  if (s.planning_latency_s > s.duration_s)
    throw_field_error("simulation.planning_latency_s", s.planning_latency_s, fmt::format("must be <= duration_s ({} s)", s.duration_s));
}

void validate(const std::vector<RiskUpdate>& updates) {
  if (updates.size() > max_risk_updates)
    throw Error(fmt::format("risk_updates: {} given, at most {} (each may replan)", updates.size(), max_risk_updates));
  for (std::size_t i = 0; i < updates.size(); ++i) {
    require_at_least(fmt::format("risk_updates[{}].t_s", i), updates[i].t_s, 0.0);
    require_finite(fmt::format("risk_updates[{}].position.x", i), updates[i].position.x);
    require_finite(fmt::format("risk_updates[{}].position.y", i), updates[i].position.y);
  }
}

const char* to_string(TrackerKind tracker) {
  switch (tracker) {
    case TrackerKind::pure_pursuit: return "pure_pursuit";
  }
  return "unknown";
}

const char* to_string(ReplanTrigger trigger) {
  switch (trigger) {
    case ReplanTrigger::detection: return "detection";
    case ReplanTrigger::update: return "update";
  }
  return "unknown";
}

const char* to_string(ReplanAction action) {
  switch (action) {
    case ReplanAction::planned: return "planned";
    case ReplanAction::kept: return "kept";
    case ReplanAction::stop: return "stop";
    case ReplanAction::passed: return "passed";
  }
  return "unknown";
}

const char* to_string(Outcome outcome) {
  switch (outcome) {
    case Outcome::rejoined: return "rejoined";
    case Outcome::stayed_on_global: return "stayed_on_global";
    case Outcome::not_rejoined: return "not_rejoined";
    case Outcome::stopped: return "stopped";
    case Outcome::collision: return "collision";
    case Outcome::cut_off: return "cut_off";
  }
  return "unknown";
}

SimulationResult simulate(const SimulationSetup& setup) {
  validate(setup.sensor);
  validate(setup.settings);
  validate(setup.risk_updates);
  validate(setup.problem);
  return Loop(setup).run();
}

}  // namespace riskpath
