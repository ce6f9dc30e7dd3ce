#pragma once
// The closed loop of paper Figure 2 and §7 (Figure 22): the vehicle drives its global path, its
// sensor detects each risk point as it comes within range, the planner computes the avoidance
// path, the vehicle follows it (kinematic bicycle, pure pursuit), the path is recomputed whenever
// a risk is detected or its estimated position changes, and the vehicle returns to the global
// path. One risk on a straight global path is the paper's double quintic; several risks, a risk
// with a radius of its own, or a road that bends, the knot chain (docs/model.md §12, §13).
// Everything is in the scenario's path frame (origin at the scenario's start, +X along the global
// path there; a straight global path is the line y = 0).

#include <cstddef>
#include <cstdint>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "riskpath/sim/bicycle.hpp"
#include "riskpath/plan/chain_planner.hpp"
#include "riskpath/plan/planner.hpp"
#include "riskpath/sim/tracker.hpp"
#include "riskpath/geometry/vec2.hpp"
#include "riskpath/units.hpp"

namespace riskpath {

/// The risk sensor (the test vehicle's millimetre-wave radar and vision, paper §7).
struct Sensor {
  /// Detection range, rear axle to a risk centre, m, > 0. Default: the distance from the
  /// scenario's start to the nearest risk, so that it is detected exactly at the start (paper §7);
  /// the others as the vehicle comes within that range of them.
  std::optional<double> range_m;
  double noise_m = 0.0;     ///< σ of each report's Gaussian error, per axis, m, >= 0; default 0
  std::uint64_t seed = 1;   ///< seed of the noise; the same seed gives the same run
};

/// A report of a risk centre that holds from t_s on (paper §2.1: the avoidance path is updated
/// when the risk point's location changes). The last report of a risk at or before its detection
/// is its first estimate; each later one triggers a replan.
struct RiskUpdate {
  double t_s = 0.0;      ///< s since the simulation's start, >= 0
  Vec2 position;         ///< reported risk centre, m, path frame
  std::size_t risk = 0;  ///< which of the problem's risks, index; default 0
};

enum class TrackerKind {
  pure_pursuit,  ///< pure pursuit on the rear axle (tracker.hpp)
};

/// How the loop is simulated. The risks' true centres are the scenario's risk positions.
struct SimulationSettings {
  double dt_s = 0.01;          ///< fixed integration step, s, in (0, 1]; default 0.01
  double duration_s = 120.0;   ///< longest run, s, > 0, at most max_simulation_steps steps of dt_s; default 120
  /// The vehicle starts on the global path this far before the scenario's start, heading along
  /// it at the scenario's speed, m, >= 0; default 5.
  double start_before_m = 5.0;
  TrackerKind tracker = TrackerKind::pure_pursuit;  ///< default pure_pursuit
  PurePursuitParams pure_pursuit;                   ///< lookahead_m
  double max_steer_rate_rad_s = std::numbers::pi / 2;  ///< steering actuator's rate limit, rad/s, > 0; default 90 deg/s
  /// Time from a new estimate to the new path taking effect, s, >= 0; default 0. Meanwhile the
  /// vehicle keeps driving its current path; the new path starts where the vehicle is then.
  double planning_latency_s = 0.0;
  /// Added to every keep-out radius when planning and when judging whether a path still clears an
  /// estimate, m, >= 0; default 0.1: room for the tracking error (the optimal paths graze it).
  double clearance_margin_m = 0.1;
  /// Within this lateral offset (m, >= 0) and heading (rad, in [0, pi/2)) of the global path a
  /// replan counts as from it (ReplanRecord::on_global_path); defaults 0.1 m and 3 deg.
  double replan_offset_m = 0.1;
  double replan_heading_rad = to_rad(3.0);
  /// Back on the global path: lateral offset and heading within these; defaults 0.1 m and 2 deg.
  double rejoin_tolerance_m = 0.1;
  double rejoin_heading_rad = to_rad(2.0);
  double brake_decel_mps2 = 5.0;  ///< emergency-stop deceleration, m/s^2, > 0; default 5 (about 0.5 g)
  double run_out_m = 10.0;        ///< the run ends this far past the avoidance path's end (or the last risk), m, > 0; default 10
};

/// Caps on what one simulation may spend (issue #13): trace rows (duration_s / dt_s), risk
/// updates (each may replan), and the distances that size the route, m.
inline constexpr double max_simulation_steps = 1e5;
inline constexpr std::size_t max_risk_updates = 1000;
inline constexpr double max_simulation_distance_m = 1e6;

/// Throw Error naming the first field out of range (`risks`: how many risks the updates may name).
void validate(const Sensor& sensor);
void validate(const SimulationSettings& settings);
void validate(const std::vector<RiskUpdate>& updates, std::size_t risks);

enum class ReplanTrigger { detection, update };

/// What the loop did with a new estimate.
enum class ReplanAction {
  planned,  ///< a new avoidance path from the vehicle's state replaced the route
  kept,     ///< the route being driven still clears the estimates (no new path was possible or needed)
  stop,     ///< no path that clears the estimates: emergency stop along the current route
  passed,   ///< the estimate lies behind the vehicle: nothing left to avoid
};

/// One new estimate and what came of it.
struct ReplanRecord {
  ReplanTrigger trigger = ReplanTrigger::detection;
  double requested_t_s = 0.0;  ///< when the estimate arrived, s
  double t_s = 0.0;            ///< when the decision took effect (requested + latency), s
  BicycleState state;          ///< the vehicle then
  std::size_t risk = 0;        ///< which risk the estimate is of, index
  Vec2 estimate;               ///< estimated risk centre, m, path frame
  bool on_global_path = false; ///< within the replan tolerances of the global path
  ReplanAction action = ReplanAction::kept;
  /// Where the global path is abeam the vehicle (when the planner ran): its arc length there, m
  /// (P0's abscissa on a straight global path), and the plan frame: origin at that point of the
  /// global path, m, path frame, +X along it (heading, rad).
  double x_start = 0.0;
  Vec2 frame_origin;
  double frame_heading_rad = 0.0;
  StartState start;                 ///< the vehicle's state the planner started from, relative to the global path
  /// The estimates the plan passes (every one ahead), m, path frame (when the planner ran).
  std::vector<Vec2> estimates_planned;
  std::optional<PlanResult> plan;         ///< the paper's planner's result, plan frame, when it ran
  /// The chain planner's, plan frame, when it ran: instead, or where the paper's found no path
  /// from off the global path (then the record's path is the chain's).
  std::optional<ChainPlanResult> chain;
  std::vector<Vec2> path;                 ///< the avoidance path as driven, every 0.1 m, path frame, when planned
  std::string reason;                     ///< why the route was kept, stopped or passed; empty when planned
};

/// The state at one time step.
struct TraceSample {
  double t_s = 0.0;
  BicycleState state;
  double station_m = 0.0;           ///< arc length of the global path abeam the rear axle, m (x where straight)
  double offset_m = 0.0;            ///< signed distance from the global path, m, > 0 left
  double relative_heading_rad = 0.0;  ///< heading relative to the global path there, rad, (-pi, pi]
  /// Rear axle to the centre of the true risk whose keep-out circle is nearest, m.
  double distance_m = 0.0;
  double cross_track_m = 0.0;       ///< signed distance to the route being followed, m, > 0 left
  int plan = -1;                    ///< index in `plans` of the avoidance path being driven; -1: the global path
  double lateral_accel_mps2 = 0.0;  ///< v^2 |tan δ| / L
  bool braking = false;
};

enum class Outcome {
  rejoined,          ///< every circle stayed clear and the vehicle is back on the global path
  stayed_on_global,  ///< every circle stayed clear without leaving the global path
  not_rejoined,      ///< every circle stayed clear but the run ended off the global path
  stopped,           ///< emergency stop (no path cleared the estimates); every circle stayed clear
  collision,         ///< a risk centre came within its keep-out radius, whatever else happened
  cut_off,           ///< duration_s ran out before the run's end (past the risks and the path by run_out_m)
};

struct SimulationSummary {
  Outcome outcome = Outcome::not_rejoined;
  std::optional<double> detection_t_s;  ///< when the first risk came within sensor range, s
  int plans_made = 0;                   ///< planner runs (the first plan and every replan)
  /// Closest approach of the rear axle to a true risk centre, m, of the risk whose keep-out
  /// circle it came nearest (least distance less radius), and when.
  double min_distance_m = 0.0;
  double min_distance_t_s = 0.0;
  std::size_t closest_risk = 0;         ///< that risk, index
  double closest_keep_out_m = 0.0;      ///< its keep-out radius, m (R_V unless its own)
  bool clear = false;                   ///< every risk's closest approach > its keep-out radius
  double max_cross_track_m = 0.0;       ///< max |cross-track error| to the route being followed, m
  double max_steer_rad = 0.0;           ///< max |δ| used
  double max_steer_rate_rad_s = 0.0;    ///< max |dδ/dt| used
  double max_lateral_accel_mps2 = 0.0;  ///< max v^2 |tan δ| / L used
  double lateral_accel_limit_mps2 = 0.0;      ///< the vehicle's a_y,max
  double lateral_accel_excess_mps2 = 0.0;     ///< max(0, used - limit)
  bool within_lateral_accel_limit = false;
  /// The planner's curvature limit as a lateral acceleration, v^2 k_max: above the vehicle's
  /// a_y,max under curvature_model paper (docs/model.md §3.2), equal to it under lateral_accel.
  double planner_lateral_accel_limit_mps2 = 0.0;
  double planned_max_lateral_accel_mps2 = 0.0;  ///< max v^2 max|k| over the planned paths driven
  bool rejoined = false;
  /// Abeam the last avoidance path's end (P10): lateral offset, m, and heading, rad, from the global path.
  std::optional<double> offset_at_path_end_m;
  std::optional<double> heading_at_path_end_rad;
  /// Distance past P10 from which the vehicle stays within the rejoin tolerances, m (0: already at P10).
  std::optional<double> settled_after_m;
  double max_planning_ms = 0.0;    ///< measured wall time of the slowest planner run
  double total_planning_ms = 0.0;
  double end_t_s = 0.0;
};

struct SimulationResult {
  std::vector<TraceSample> trace;
  std::vector<ReplanRecord> plans;
  SimulationSummary summary;
  double sensor_range_m = 0.0;  ///< the range used, m
};

const char* to_string(TrackerKind tracker);
const char* to_string(ReplanTrigger trigger);
const char* to_string(ReplanAction action);
const char* to_string(Outcome outcome);

/// What one run of the loop needs (a scenario's plan and simulate sections: io/scenario.hpp
/// simulation_setup()).
struct SimulationSetup {
  /// The true risks, the vehicle, the distance convention, the corridor and the road, path frame;
  /// each plan is made for the estimates of the risks detected and ahead, from the vehicle's state.
  PlanningProblem problem;
  OptimizerSettings optimizer;           ///< how each plan is made
  Sensor sensor;                         ///< when the risk is detected, how its reports err
  std::vector<RiskUpdate> risk_updates;  ///< later reports of the risk centre, by time
  SimulationSettings settings;           ///< the loop's step, tracker, margins and ends
};

/// Simulates the loop. Deterministic: the latency is the configured one, never measured; the
/// noise is seeded. Throws Error on bad settings.
SimulationResult simulate(const SimulationSetup& setup);

}  // namespace riskpath
