#include "riskpath/sim/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <utility>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "detail/random.hpp"
#include "riskpath/error.hpp"
#include "riskpath/geometry/geo.hpp"
#include "riskpath/units.hpp"

namespace riskpath {
namespace {

/// Spacing of the waypoints the tracker follows along an avoidance path, m.
constexpr double route_spacing_m = 0.02;
/// ReplanRecord::path keeps every this many of the route's points (0.1 m apart).
constexpr std::size_t path_record_stride = 5;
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

/// The global path in the scenario's path frame: the road where it bends, else the +X axis.
class GlobalPath {
 public:
  explicit GlobalPath(const std::optional<Road>& road) : road_(road ? &*road : nullptr) {}
  const Road* road() const { return road_; }
  RoadPoint at(double s) const { return road_ ? road_->at(s) : RoadPoint{{s, 0.0}, 0.0, 0.0, 0.0}; }
  /// Where `p` lies from the global path: its arc length s and signed offset d, m (looked for
  /// near arc length `s_near` first, where given).
  Vec2 project(Vec2 p) const { return road_ ? road_->project(p) : p; }
  Vec2 project(Vec2 p, double s_near) const { return road_ ? road_->project(p, s_near, projection_window_m) : p; }
  /// How far along it `p` lies, m.
  double station(Vec2 p) const { return project(p).x; }
  /// Its points from arc length `from` to `to`, m: the two ends where it is straight, else about
  /// every road_step_m where the road bends (within its polyline), the ends beyond it.
  std::vector<Vec2> points(double from, double to) const {
    if (!road_) return {at(from).position, at(to).position};
    std::vector<Vec2> out{at(from).position};
    const double a = std::max(from, road_->begin_s()), b = std::min(to, road_->end_s());
    const int n = b > a ? std::max(1, static_cast<int>(std::ceil((b - a) / road_step_m))) : -1;
    for (int i = 0; i <= n; ++i) {
      const Vec2 p = at(a + (b - a) * i / n).position;
      if (distance(p, out.back()) > 1e-9) out.push_back(p);
    }
    if (distance(at(to).position, out.back()) > 1e-9) out.push_back(at(to).position);
    return out;
  }

  /// Spacing of the route's points along a road, m.
  static constexpr double road_step_m = 0.1;
  /// How far along the road a step's projection looks from the last one first, m.
  static constexpr double projection_window_m = 10.0;

 private:
  const Road* road_;
};

/// A route to drive and which stretch of it is an avoidance path.
struct ActiveRoute {
  PurePursuitTracker tracker;
  int plan = -1;               ///< index of the plan whose avoidance path it holds; -1: the global path only
  double s_begin = 0.0;        ///< arc length of P0 on the route, m
  double s_end = 0.0;          ///< arc length of the avoidance path's end, m
  double station_end = 0.0;    ///< the global path's arc length at the avoidance path's end, m (its x where straight)
};

/// Where routes run: the global path from behind the vehicle's start to beyond where it can get.
struct Track {
  const SimulationSettings& settings;
  GlobalPath global_path;
  double wheelbase_m;
  double s_back;  ///< the routes' first station, m, behind the vehicle's start
  double s_far;   ///< the global path's last station, m, beyond the farthest the vehicle can drive

  Track(const SimulationSettings& s, const PlanningProblem& problem)
      : settings(s),
        global_path(problem.road),
        wheelbase_m(problem.vehicle.wheelbase_m),
        s_back(-s.start_before_m - 1.0),
        s_far(-s.start_before_m + problem.vehicle.speed_mps * s.duration_s + s.pure_pursuit.lookahead_m + 1.0) {}

  ActiveRoute global(Vec2 position) const {
    return {PurePursuitTracker(Route(global_path.points(s_back, s_far)), settings.pure_pursuit, wheelbase_m, position)};
  }

  /// Behind P0 (at `p0`, heading `yaw` in the path frame) the route runs back along the start
  /// tangent; then the avoidance path's points (`path`, path frame); then the global path on from
  /// its end (at station `end`).
  ActiveRoute avoidance(Vec2 p0, double yaw, const std::vector<Vec2>& path, double path_length, double end, int plan,
                        Vec2 position) const {
    const double back = std::max(1.0, global_path.station(p0) - s_back);
    std::vector<Vec2> points{p0 - back * Vec2{std::cos(yaw), std::sin(yaw)}};
    points.insert(points.end(), path.begin(), path.end());
    const double last = std::max(s_far, end + settings.run_out_m + settings.pure_pursuit.lookahead_m + 1.0);
    const std::vector<Vec2> on = global_path.points(end, last);
    for (std::size_t i = 1; i < on.size(); ++i)
      if (distance(on[i], points.back()) > 1e-9) points.push_back(on[i]);
    return {PurePursuitTracker(Route(points), settings.pure_pursuit, wheelbase_m, position), plan, back, back + path_length, end};
  }
};

/// An estimate waiting for its latency to pass.
struct Request {
  ReplanTrigger trigger;
  double requested_t_s;
  double due_t_s;
  std::size_t risk;
  Vec2 estimate;
};

/// The sensor's side of the loop: detection of each risk, the reports (each with its noise) and
/// the estimates waiting for the planning latency.
class Reports {
 public:
  Reports(const SimulationSetup& setup, double range_m)
      : updates_(setup.risk_updates), noise_(setup.sensor.seed, setup.sensor.noise_m), range_m_(range_m),
        latency_s_(setup.settings.planning_latency_s) {
    for (const RiskPoint& r : setup.problem.risks) truth_.push_back(r.position);
    latest_ = truth_;
    detected_.assign(truth_.size(), false);
    std::stable_sort(updates_.begin(), updates_.end(),
                     [](const RiskUpdate& a, const RiskUpdate& b) { return a.t_s < b.t_s; });
  }

  /// Detections at `t` (each risk once the vehicle at `position` is within range of it; its last
  /// report so far is its first estimate), then every later report due. Returns whether a risk
  /// was first detected at this step.
  bool sense(double t, Vec2 position) {
    std::vector<std::size_t> now;
    for (std::size_t i = 0; i < truth_.size(); ++i)
      if (!detected_[i] && distance(position, truth_[i]) <= range_m_ + detection_tolerance_m) now.push_back(i);
    std::vector<Request> updates;
    for (; next_update_ < updates_.size() && updates_[next_update_].t_s <= t; ++next_update_) {
      const RiskUpdate& u = updates_[next_update_];
      if (detected_[u.risk]) updates.push_back({ReplanTrigger::update, t, 0.0, u.risk, u.position});
      else latest_[u.risk] = u.position;
    }
    // The updates first: a plan at a detection then has every other risk's latest estimate.
    for (const Request& u : updates) request(u.trigger, t, u.risk, u.estimate);
    for (const std::size_t i : now) {
      detected_[i] = true;
      request(ReplanTrigger::detection, t, i, latest_[i]);
    }
    return !now.empty();
  }

  std::deque<Request>& pending() { return pending_; }
  const std::deque<Request>& pending() const { return pending_; }

 private:
  void request(ReplanTrigger trigger, double t, std::size_t risk, Vec2 reported) {
    pending_.push_back({trigger, t, t + latency_s_, risk, reported + noise_.draw()});
  }

  std::vector<RiskUpdate> updates_;
  Noise noise_;
  std::vector<Vec2> truth_;
  std::vector<Vec2> latest_;  // each risk's last report before its detection (its true centre if none)
  std::vector<bool> detected_;
  double range_m_;
  double latency_s_;
  std::size_t next_update_ = 0;
  std::deque<Request> pending_;
};

/// Closest approach, tracking error, steering and lateral acceleration over the trace.
void summarise_trace(const std::vector<TraceSample>& trace, SimulationSummary& s) {
  s.min_distance_m = trace.front().distance_m;
  for (std::size_t i = 0; i < trace.size(); ++i) {
    const TraceSample& a = trace[i];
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

/// Each risk's closest approach over the trace: the one nearest its keep-out circle, and whether
/// every circle stayed clear.
void summarise_clearance(const std::vector<TraceSample>& trace, const PlanningProblem& problem, SimulationSummary& s) {
  double least_room = INFINITY;
  s.clear = true;
  for (std::size_t r = 0; r < problem.risks.size(); ++r) {
    const double keep_out = keep_out_m(problem.risks[r], problem.vehicle);
    double closest = INFINITY, at = 0.0;
    for (const TraceSample& a : trace) {
      const double d = distance(a.state.position, problem.risks[r].position);
      if (d < closest) closest = d, at = a.t_s;
    }
    s.clear = s.clear && closest > keep_out;
    if (closest - keep_out < least_room) {
      least_room = closest - keep_out;
      s.min_distance_m = closest, s.min_distance_t_s = at, s.closest_risk = r, s.closest_keep_out_m = keep_out;
    }
  }
}

/// The limits against what was used and planned, and the planner's time.
void summarise_plans(const std::vector<ReplanRecord>& plans, const Vehicle& vehicle, SimulationSummary& s) {
  s.lateral_accel_limit_mps2 = vehicle.max_lateral_accel_mps2;
  s.lateral_accel_excess_mps2 = std::max(0.0, s.max_lateral_accel_mps2 - s.lateral_accel_limit_mps2);
  s.within_lateral_accel_limit = s.lateral_accel_excess_mps2 == 0.0;
  s.planner_lateral_accel_limit_mps2 = lateral_accel(vehicle, max_curvature(vehicle));
  for (const ReplanRecord& r : plans) {
    if (!r.plan && !r.chain) continue;
    const double runtime_ms = (r.plan ? r.plan->runtime_ms : 0.0) + (r.chain ? r.chain->runtime_ms : 0.0);
    s.max_planning_ms = std::max(s.max_planning_ms, runtime_ms);
    s.total_planning_ms += runtime_ms;
    const Evaluation& e = r.chain ? r.chain->evaluation : r.plan->evaluation;
    if (r.action == ReplanAction::planned)
      s.planned_max_lateral_accel_mps2 = std::max(s.planned_max_lateral_accel_mps2, e.metrics.max_lateral_accel_mps2);
  }
}

/// How the run ended: where the vehicle left the avoidance path, whether it settled back on the
/// global path, and the outcome.
void summarise_end(const std::vector<TraceSample>& trace, const ActiveRoute& route, const SimulationSettings& settings,
                   bool braking, bool cut_off, SimulationSummary& s) {
  const auto aligned = [&settings](const TraceSample& a) {
    return std::abs(a.offset_m) <= settings.rejoin_tolerance_m && std::abs(a.relative_heading_rad) <= settings.rejoin_heading_rad;
  };
  if (route.plan >= 0 && trace.back().station_m >= route.station_end) {
    const auto at_end = std::find_if(trace.begin(), trace.end(), [&route](const TraceSample& a) {
      return a.station_m >= route.station_end;
    });
    s.offset_at_path_end_m = at_end->offset_m;
    s.heading_at_path_end_rad = at_end->relative_heading_rad;
    auto settled = trace.end();
    while (settled != trace.begin() && aligned(*(settled - 1))) --settled;
    if (settled != trace.end()) s.settled_after_m = std::max(0.0, settled->station_m - route.station_end);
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

/// The sensor's default range: the distance from the scenario's start to the nearest risk, m.
double default_range_m(const PlanningProblem& problem) {
  double range = INFINITY;
  for (const RiskPoint& r : problem.risks) range = std::min(range, norm(r.position));
  return range;
}

/// The loop of paper Figure 2: sense, decide on each estimate that falls due, follow, record, step.
class Loop {
 public:
  explicit Loop(const SimulationSetup& setup)
      : setup_(setup),
        settings_(setup.settings),
        vehicle_(setup.problem.vehicle),
        limits_{vehicle_.wheelbase_m, vehicle_.max_steer_rad, settings_.max_steer_rate_rad_s},
        track_(settings_, setup.problem),
        reports_(setup, setup.sensor.range_m.value_or(default_range_m(setup.problem))),
        state_(start_state()),
        route_(track_.global(state_.position)),
        estimates_(setup.problem.risks.size()) {
    result_.sensor_range_m = setup.sensor.range_m.value_or(default_range_m(setup.problem));
    for (const RiskPoint& r : setup.problem.risks) last_station_ = std::max(last_station_, track_.global_path.station(r.position));
  }

  SimulationResult run() {
    std::deque<Request>& pending = reports_.pending();
    for (long k = 0;; ++k) {
      const double t = static_cast<double>(k) * settings_.dt_s;
      if (reports_.sense(t, state_.position) && !result_.summary.detection_t_s) result_.summary.detection_t_s = t;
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
    summarise_clearance(result_.trace, setup_.problem, result_.summary);
    summarise_plans(result_.plans, vehicle_, result_.summary);
    summarise_end(result_.trace, route_, settings_, braking_, cut_off_, result_.summary);
    return std::move(result_);
  }

 private:
  /// On the global path start_before_m before the scenario's start, heading along it.
  BicycleState start_state() const {
    const RoadPoint at = track_.global_path.at(-settings_.start_before_m);
    return {at.position, at.heading_rad, vehicle_.speed_mps, 0.0};
  }

  /// The vehicle's state relative to the global path: (station, offset) and heading from it.
  struct Relative {
    Vec2 station;
    double heading_rad;
  };
  Relative relative(const BicycleState& state) const {
    const Vec2 sd = result_.trace.empty() ? track_.global_path.project(state.position)
                                          : track_.global_path.project(state.position, result_.trace.back().station_m);
    return {sd, std::remainder(state.heading - track_.global_path.at(sd.x).heading_rad, 2.0 * std::numbers::pi)};
  }

  /// What to do with a new estimate (see docs/simulation.md, "Replanning"):
  /// 1. behind the vehicle: nothing to avoid;
  /// 2. plan a new path from the vehicle's state, past every estimate ahead: its offset from the
  ///    global path, its heading and the curvature of its steering angle (start_state,
  ///    docs/model.md §2.5, §12);
  /// 3. if no feasible path exists from there: keep the current route if what is left of it
  ///    clears every estimate ahead by its keep-out radius plus the margin;
  /// 4. otherwise brake to a standstill along the current route and say so.
  void decide(const Request& request, double t) {
    estimates_[request.risk] = request.estimate;
    ReplanRecord record;
    record.trigger = request.trigger;
    record.requested_t_s = request.requested_t_s;
    record.t_s = t;
    record.state = state_;
    record.risk = request.risk;
    record.estimate = request.estimate;
    const Relative now = relative(state_);
    record.on_global_path = std::abs(now.station.y) <= settings_.replan_offset_m &&
                            std::abs(now.heading_rad) <= settings_.replan_heading_rad;
    if (!(track_.global_path.station(request.estimate) > now.station.x)) {
      record.action = ReplanAction::passed;
      record.reason = "the estimate is behind the vehicle";
    } else {
      replan(record, now);
      if (record.action != ReplanAction::planned) keep_or_stop(record, now.station.x);
    }
    result_.plans.push_back(std::move(record));
  }

  /// The risks detected whose estimates lie ahead of station `s`: indices; with `reaching`, also
  /// those behind whose keep-out circle (with the margin) still reaches ahead of it.
  std::vector<std::size_t> ahead_of(double s, bool reaching = false) const {
    std::vector<std::size_t> out;
    for (std::size_t i = 0; i < estimates_.size(); ++i) {
      if (!estimates_[i]) continue;
      const double reach = reaching ? needed(i) : 0.0;
      if (track_.global_path.station(*estimates_[i]) + reach > s) out.push_back(i);
    }
    return out;
  }

  /// Risk i's keep-out radius with the margin, m.
  double needed(std::size_t i) const { return keep_out_m(setup_.problem.risks[i], vehicle_) + settings_.clearance_margin_m; }

  /// The problem of a plan from the vehicle's state `now`: the estimates ahead in the plan frame
  /// (origin on the global path abeam the vehicle), every keep-out radius with the margin, the
  /// road from there, the start state. The steering's curvature is held within k_max, which a plan
  /// cannot start beyond (the tracker may have asked for a little more); along a road it is
  /// counted from the road's parallel at the vehicle's offset.
  PlanningProblem problem_from(const Relative& now, const PlaneFrame& frame) const {
    PlanningProblem problem = setup_.problem;
    problem.risks.clear();
    for (const std::size_t i : ahead_of(now.station.x)) {
      RiskPoint r = setup_.problem.risks[i];
      r.position = frame.to_path(*estimates_[i]);
      if (r.radius_m) *r.radius_m += settings_.clearance_margin_m;
      problem.risks.push_back(r);
    }
    problem.vehicle.radius_m = clearance_needed();
    if (setup_.problem.road) problem.road = setup_.problem.road->rebased(now.station.x);
    const double k_max = max_curvature(problem.vehicle);
    const double k_road = track_.global_path.at(now.station.x).curvature;
    const double curvature = std::clamp(bicycle_curvature(state_.steer, vehicle_.wheelbase_m), -k_max, k_max);
    problem.start_state = {now.station.y, now.heading_rad, curvature - k_road / (1.0 - k_road * now.station.y)};
    return problem;
  }

  /// Step 2: a new avoidance path from the vehicle's state `now`, past every estimate ahead.
  void replan(ReplanRecord& record, const Relative& now) {
    const RoadPoint abeam = track_.global_path.at(now.station.x);
    const PlaneFrame frame{abeam.position, abeam.heading_rad};  // the plan frame, in the path frame
    record.x_start = now.station.x;
    record.frame_origin = frame.origin;
    record.frame_heading_rad = frame.heading_rad;
    try {
      const PlanningProblem problem = problem_from(now, frame);
      record.start = problem.start_state;
      for (const RiskPoint& r : problem.risks) record.estimates_planned.push_back(frame.from_path(r.position));
      if (!needs_chain(problem)) {
        PlanResult planned = plan(problem, settings_before_chain(problem, setup_.optimizer));
        ++result_.summary.plans_made;
        if (planned.status == PlanStatus::planned) {
          const AvoidancePath path = path_of(problem, planned.params);
          drive(record, frame, path.sample(route_spacing_m), now.station.x);
        } else {
          record.reason = fmt::format("no feasible path: {}", fmt::join(planned.reasons, "; "));
        }
        record.plan = std::move(planned);
        if (record.action != ReplanAction::planned && chain_plans_instead(problem, setup_.optimizer))
          plan_the_chain(record, problem, frame, now.station.x);
      } else {
        plan_the_chain(record, problem, frame, now.station.x);
      }
    } catch (const Error& e) {
      record.reason = fmt::format("not plannable: {}", e.what());
    }
  }

  /// Step 2 by the knot chain (docs/model.md §12): `problem` in the plan `frame`, from station `s`.
  void plan_the_chain(ReplanRecord& record, const PlanningProblem& problem, const PlaneFrame& frame, double s) {
    ChainPlanResult planned = plan_chain(problem, setup_.optimizer);
    ++result_.summary.plans_made;
    if (planned.status == PlanStatus::planned) {
      const KnotChain chain = ChainFitness(problem).chain(planned.params);
      record.reason.clear();
      drive(record, frame, problem.road ? chain.sample_on(*problem.road, route_spacing_m) : chain.sample(route_spacing_m), s);
    } else if (!record.plan) {
      record.reason = fmt::format("no feasible path: {}", fmt::join(planned.reasons, "; "));
    } else {
      record.reason += fmt::format("; nor past the knot chain: {}", fmt::join(planned.reasons, "; "));
    }
    record.chain = std::move(planned);
  }

  /// The route of a planned path (`samples` in the plan `frame`, whose end lies on the global
  /// path), unless it passes an estimate behind the vehicle (station `s`; left out of the plan)
  /// within its keep-out radius and the margin.
  void drive(ReplanRecord& record, const PlaneFrame& frame, const std::vector<PathSample>& samples, double s) {
    std::vector<Vec2> points;
    for (const PathSample& p : samples) points.push_back(frame.from_path(p.position));
    for (const std::size_t i : ahead_of(s, true)) {
      if (track_.global_path.station(*estimates_[i]) > s) continue;  // planned past
      double closest = INFINITY;
      for (Vec2 p : points) closest = std::min(closest, distance(p, *estimates_[i]));
      if (!(closest > needed(i))) {
        record.reason = fmt::format("the new path passes {:.3f} m from the estimate of risk {} behind the vehicle "
                                    "(<= its keep-out + margin {:.3f} m)", closest, i, needed(i));
        return;
      }
    }
    const double end = record.x_start + (samples.back().road ? samples.back().road->s_m : samples.back().position.x);
    route_ = track_.avoidance(points.front(), frame.heading_rad + record.start.heading_rad, points, samples.back().s, end,
                              static_cast<int>(result_.plans.size()), state_.position);
    for (std::size_t i = 0; i < points.size(); i += path_record_stride) record.path.push_back(points[i]);
    if ((points.size() - 1) % path_record_stride != 0) record.path.push_back(points.back());
    record.action = ReplanAction::planned;
  }

  /// Steps 3 and 4: keep the route if what is left of it clears every estimate ahead of station
  /// `s`, else brake.
  void keep_or_stop(ReplanRecord& record, double s) {
    double room = INFINITY, clearance = 0.0, least = 0.0;
    std::size_t tightest = record.risk;
    for (const std::size_t i : ahead_of(s, true)) {
      const double d = route_.tracker.route().min_distance_after(*estimates_[i], route_.tracker.progress());
      if (d - needed(i) < room) room = d - needed(i), clearance = d, least = needed(i), tightest = i;
    }
    const bool clears = room > 0.0;
    record.action = clears ? ReplanAction::kept : ReplanAction::stop;
    const std::string which = estimates_.size() > 1 ? fmt::format(" of risk {}", tightest) : "";
    record.reason += fmt::format("{}the current route passes {:.3f} m from the estimate{} ({} {} + margin {:.3f} m){}",
                                 record.reason.empty() ? "" : "; ", clearance, which, clears ? ">" : "<=",
                                 setup_.problem.risks[tightest].radius_m ? "its radius_m" : "R_V", least,
                                 clears ? "" : ": emergency stop");
    if (!clears) braking_ = true;
  }

  double clearance_needed() const { return vehicle_.radius_m + settings_.clearance_margin_m; }

  void record(double t, const PurePursuitTracker::Command& command) {
    TraceSample sample;
    sample.t_s = t;
    sample.state = state_;
    const Relative now = relative(state_);
    sample.station_m = now.station.x;
    sample.offset_m = now.station.y;
    sample.relative_heading_rad = now.heading_rad;
    double room = INFINITY;
    for (const RiskPoint& r : setup_.problem.risks) {
      const double d = distance(state_.position, r.position);
      if (d - keep_out_m(r, vehicle_) < room) room = d - keep_out_m(r, vehicle_), sample.distance_m = d;
    }
    sample.cross_track_m = command.projection.cross_track;
    const double s = command.projection.s;
    if (route_.plan >= 0 && s >= route_.s_begin && s <= route_.s_end) sample.plan = route_.plan;
    sample.lateral_accel_mps2 =
        state_.speed * state_.speed * std::abs(bicycle_curvature(state_.steer, vehicle_.wheelbase_m));
    sample.braking = braking_;
    result_.trace.push_back(sample);
  }

  /// Past the last risk (and the avoidance path's end) by run_out_m with no estimate pending.
  bool reached_end() const {
    const double end = std::max(last_station_, route_.plan >= 0 ? route_.station_end : last_station_) + settings_.run_out_m;
    return reports_.pending().empty() && result_.trace.back().station_m >= end;
  }

  bool finished(double t) const {
    if (braking_ && state_.speed == 0.0) return true;
    if (t + 0.5 * settings_.dt_s >= settings_.duration_s) return true;
    return reached_end();
  }

  const SimulationSetup& setup_;
  const SimulationSettings& settings_;
  const Vehicle& vehicle_;
  BicycleLimits limits_;
  Track track_;
  Reports reports_;
  BicycleState state_;
  ActiveRoute route_;
  std::vector<std::optional<Vec2>> estimates_;  // each risk's latest estimate, once detected
  double last_station_ = -INFINITY;             // the farthest true risk's station, m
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

void validate(const std::vector<RiskUpdate>& updates, std::size_t risks) {
  if (updates.size() > max_risk_updates)
    throw Error(fmt::format("risk_updates: {} given, at most {} (each may replan)", updates.size(), max_risk_updates));
  for (std::size_t i = 0; i < updates.size(); ++i) {
    if (updates[i].risk >= risks)
      throw Error(fmt::format("risk_updates[{}].risk = {}: the scenario has {} risk{} (indices from 0)", i, updates[i].risk, risks,
                              risks == 1 ? "" : "s"));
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
  validate(setup.problem);
  validate(setup.risk_updates, setup.problem.risks.size());
  require_planner_for(setup.problem, setup.optimizer);  // (a plan of the chain's, past the risks ahead)
  return Loop(setup).run();
}

}  // namespace riskpath
