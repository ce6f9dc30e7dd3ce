#pragma once
// The closed loop of paper Figure 2 and §7 (Figure 22): the vehicle drives its global path, its
// sensor detects the risk point, the planner computes the avoidance path, the vehicle follows it
// (kinematic bicycle, pure pursuit), the path is recomputed whenever the risk's estimated position
// changes, and the vehicle returns to the global path. Everything is in the scenario's path frame
// (origin at the scenario's start, +X along the global path, which is the line y = 0).

#include <cstddef>
#include <cstdint>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "riskpath/sim/bicycle.hpp"
#include "riskpath/plan/planner.hpp"
#include "riskpath/sim/tracker.hpp"
#include "riskpath/geometry/vec2.hpp"

namespace riskpath {

/// The risk sensor (the test vehicle's millimetre-wave radar and vision, paper §7).
struct Sensor {
  /// Detection range, rear axle to the risk centre, m, > 0. Default: the distance from the
  /// scenario's start to the risk, so that the risk is detected exactly at the start (paper §7).
  std::optional<double> range_m;
  double noise_m = 0.0;     ///< σ of each report's Gaussian error, per axis, m, >= 0; default 0
  std::uint64_t seed = 1;   ///< seed of the noise; the same seed gives the same run
};

/// A report of the risk centre that holds from t_s on (paper §2.1: the avoidance path is updated
/// when the risk point's location changes). The last report at or before the detection is the
/// first estimate; each later one triggers a replan.
struct RiskUpdate {
  double t_s = 0.0;  ///< s since the simulation's start, >= 0
  Vec2 position;     ///< reported risk centre, m, path frame
};

enum class TrackerKind {
  pure_pursuit,  ///< pure pursuit on the rear axle (tracker.hpp)
};

/// How the loop is simulated. The risk's true centre is the scenario's risk position.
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
  /// Added to R_V when planning and when judging whether a path still clears an estimate, m, >= 0;
  /// default 0.1: room for the tracking error (the optimal paths graze the vehicle circle).
  double clearance_margin_m = 0.1;
  /// A replan may start a new double quintic only where the vehicle is this close to the global
  /// path (lateral offset m, >= 0; heading rad, in [0, pi/2)); defaults 0.1 m and 3 deg.
  double replan_offset_m = 0.1;
  double replan_heading_rad = 3.0 * std::numbers::pi / 180.0;
  /// Back on the global path: lateral offset and heading within these; defaults 0.1 m and 2 deg.
  double rejoin_tolerance_m = 0.1;
  double rejoin_heading_rad = 2.0 * std::numbers::pi / 180.0;
  double brake_decel_mps2 = 5.0;  ///< emergency-stop deceleration, m/s^2, > 0; default 5 (about 0.5 g)
  double run_out_m = 10.0;        ///< the run ends this far past the avoidance path's end (or the risk), m, > 0; default 10
};

/// Caps on what one simulation may spend (issue #13): trace rows (duration_s / dt_s), risk
/// updates (each may replan), and the distances that size the route, m.
inline constexpr double max_simulation_steps = 1e5;
inline constexpr std::size_t max_risk_updates = 1000;
inline constexpr double max_simulation_distance_m = 1e6;

/// Throw Error naming the first field out of range.
void validate(const Sensor& sensor);
void validate(const SimulationSettings& settings);
void validate(const std::vector<RiskUpdate>& updates);

enum class ReplanTrigger { detection, update };

/// What the loop did with a new estimate.
enum class ReplanAction {
  planned,  ///< a new avoidance path from the vehicle's position replaced the route
  kept,     ///< the route being driven still clears the estimate (no new path was possible or needed)
  stop,     ///< no path that clears the estimate: emergency stop along the current route
  passed,   ///< the estimate lies behind the vehicle: nothing left to avoid
};

/// One new estimate and what came of it.
struct ReplanRecord {
  ReplanTrigger trigger = ReplanTrigger::detection;
  double requested_t_s = 0.0;  ///< when the estimate arrived, s
  double t_s = 0.0;            ///< when the decision took effect (requested + latency), s
  BicycleState state;          ///< the vehicle then
  Vec2 estimate;               ///< estimated risk centre, m, path frame
  bool on_global_path = false; ///< within the replan tolerances of the global path
  ReplanAction action = ReplanAction::kept;
  double x_start = 0.0;             ///< P0's abscissa, m, path frame (when the planner ran)
  StartState start;                 ///< the vehicle's state the planner started from, relative to the global path
  std::optional<PlanResult> plan;   ///< the planner's result, in the plan frame (origin P0), when it ran
  std::string reason;               ///< why the route was kept, stopped or passed; empty when planned
};

/// The state at one time step.
struct TraceSample {
  double t_s = 0.0;
  BicycleState state;
  double distance_m = 0.0;          ///< rear axle to the true risk centre, m
  double cross_track_m = 0.0;       ///< signed distance to the route being followed, m, > 0 left
  int plan = -1;                    ///< index in `plans` of the avoidance path being driven; -1: the global path
  double lateral_accel_mps2 = 0.0;  ///< v^2 |tan δ| / L
  bool braking = false;
};

enum class Outcome {
  rejoined,          ///< the circle stayed clear and the vehicle is back on the global path
  stayed_on_global,  ///< the circle stayed clear without leaving the global path
  not_rejoined,      ///< the circle stayed clear but the run ended off the global path
  stopped,           ///< emergency stop (no path cleared the estimate); the circle stayed clear
  collision,         ///< the risk centre came within the vehicle circle, whatever else happened
  cut_off,           ///< duration_s ran out before the run's end (past the risk and the path by run_out_m)
};

struct SimulationSummary {
  Outcome outcome = Outcome::not_rejoined;
  std::optional<double> detection_t_s;  ///< when the risk came within sensor range, s
  int plans_made = 0;                   ///< planner runs (the first plan and every replan)
  double min_distance_m = 0.0;          ///< closest approach of the rear axle to the true risk centre, m
  double min_distance_t_s = 0.0;
  bool clear = false;                   ///< min distance > R_V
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
  /// At the abscissa of the last avoidance path's end (P10): lateral offset, m, and heading, rad.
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
  /// The true risk, the vehicle, the distance convention and the corridor, path frame; each plan
  /// is made for an estimate of the risk from the vehicle's position.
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
