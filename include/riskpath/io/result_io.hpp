#pragma once
// Outputs: result JSON, waypoint CSV, RFC 7946 GeoJSON (written whole or not at all: io/files.hpp).

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "riskpath/plan/chain_planner.hpp"
#include "riskpath/plan/planner.hpp"
#include "riskpath/io/files.hpp"
#include "riskpath/io/scenario.hpp"

namespace riskpath {

/// Most waypoints one path's output may hold (JSON, CSV, GeoJSON): ~20 MB of result JSON.
inline constexpr double max_output_waypoints = 100000;

/// Which frame waypoints are given in.
enum class WaypointFrame {
  path,      ///< the path frame: x along the global path from the start, heading from it (default)
  scenario,  ///< the scenario's own: local x, y, or metres east/north of `start` (geodetic), yaw ENU
};

struct OutputOptions {
  /// Waypoint spacing along the path, m, > 0, and at least the path's length / max_output_waypoints; default 0.1.
  double spacing_m = 0.1;
  std::string spacing_field = "spacing_m";  ///< how messages name the spacing (the CLI: "--spacing")
  WaypointFrame frame = WaypointFrame::path;  ///< the waypoints' frame (JSON and CSV); default path
};

/// One waypoint in the scenario's frame (WaypointFrame::scenario).
struct ScenarioWaypoint {
  double s = 0.0;          ///< arc length from P0, m
  Vec2 position;           ///< local x, y, or metres east/north of `start` (geodetic), m
  double yaw_rad = 0.0;    ///< direction of travel, rad CCW from the frame's +X (east where geodetic), (-pi, pi]
  double curvature = 0.0;  ///< signed, 1/m (> 0 turning left)
  double t_s = 0.0;        ///< time along the path at the planned speed, s
  double speed_mps = 0.0;  ///< the planned speed, m/s
  std::optional<GeoPoint> geo;  ///< lon/lat, geodetic scenarios only
  std::optional<RoadStation> road;  ///< the arc length along the road and the offset d, where it bends
};

/// The samples of a path (the paper's two quintics, or a chain past several risks) every
/// options.spacing_m: what every output below writes. Throws Error naming options.spacing_field
/// where the spacing is not > 0 or would give more than max_output_waypoints.
std::vector<PathSample> output_samples(const AvoidancePath& path, const OutputOptions& options);
/// A chain on a straight global path, or on `road` where it bends (KnotChain::sample_on).
std::vector<PathSample> output_samples(const KnotChain& chain, const std::optional<Road>& road, const OutputOptions& options);

/// A path's samples (output_samples) in the scenario's frame.
std::vector<ScenarioWaypoint> scenario_waypoints(const Scenario& scenario, const std::vector<PathSample>& samples);

/// The path of `samples` as JSON shaped like ROS's nav_msgs/Path, in the scenario's frame:
/// header.frame_id `frame_id`, and each pose's position, unit orientation quaternion (yaw about
/// +z) and header.stamp, the time along the path. For a message converter; no ROS needed.
nlohmann::json ros_path_json(const Scenario& scenario, const std::vector<PathSample>& samples,
                             const std::string& frame_id);

/// A number for JSON: null where it is not finite (JSON has no NaN or infinity).
nlohmann::json number_or_null(double value);

/// The `frame` key of every result: the path frame's origin and direction in the scenario's frame.
nlohmann::json frame_json(const Scenario& scenario);
/// The `limits` key of every result: the vehicle's limits (k_max, heading, R_V, a_y, v, model).
nlohmann::json limits_json(const Vehicle& vehicle);
/// The keys every result of a scenario has, path or not (plan, evaluate, compare): `frame`,
/// `limits` and `risk` (its position, peak, decay and distance convention), or where the problem
/// is the chain's (needs_chain), `risks` (each with its keep-out radius_m); where the global path bends, `global_path`
/// (the road every metre, path frame, and `global_path_geodetic` where geodetic).
nlohmann::json context_json(const Scenario& scenario);
/// A start state {offset_m, heading_deg, curvature}, as the scenario key `start_state` gives it.
nlohmann::json start_state_json(const StartState& state);
/// A curve's free variables {x1, x2, x3, x4, h}, m.
nlohmann::json params_json(const AvoidanceParams& params);

/// The result JSON of a plan (keys in the README). Infeasible plans carry no path.
nlohmann::json plan_to_json(const Scenario& scenario, const PlanResult& result, const OutputOptions& options);
/// The result JSON of one given curve (`riskpath evaluate`): the plan keys without `optimizer`.
nlohmann::json evaluation_to_json(const Scenario& scenario, const AvoidanceParams& params,
                                  const OutputOptions& options);
/// As above, with the curve's report `evaluation` (Fitness::evaluate of `params`) already made.
nlohmann::json evaluation_to_json(const Scenario& scenario, const AvoidanceParams& params, const Evaluation& evaluation,
                                  const OutputOptions& options);
/// A chain's free variables {offsets_m, shapes [{p1, p2, p3, p4}], exit_length_m}.
nlohmann::json chain_params_json(const ChainParams& params);
/// The result JSON of a plan past several risks (plan_chain): as plan_to_json, with `chain` (its
/// knots) and `params` (chain_params_json), and `control_points` per segment.
nlohmann::json chain_plan_to_json(const Scenario& scenario, const ChainPlanResult& result, const OutputOptions& options);
/// The result JSON of one given chain (`riskpath evaluate` past several risks) and its report.
nlohmann::json chain_evaluation_to_json(const Scenario& scenario, const ChainParams& params, const Evaluation& evaluation,
                                        const OutputOptions& options);
/// Waypoints (output_samples) as CSV: s,x,y,heading_deg,curvature in the path frame,
/// s,x,y,yaw_rad,curvature,t_s,speed_mps in the scenario's (`frame`); + lon_deg,lat_deg for
/// geodetic scenarios; + road_s_m,offset_m where the global path bends (heading_deg then from the
/// road's direction).
std::string waypoints_csv(const Scenario& scenario, const std::vector<PathSample>& samples, WaypointFrame frame);
/// GeoJSON FeatureCollection: the path LineString ([lon, lat]) of `samples` with its `risk`, the
/// global path, the risk points with their keep-out radii. Coordinates to 6 decimals (~0.1 m, RFC
/// 7946 §11.2); a line crossing the antimeridian is cut there into a MultiLineString (RFC 7946
/// §3.1.9). Throws Error for local scenarios (GeoJSON is WGS84 lon/lat by definition).
nlohmann::json path_geojson(const Scenario& scenario, const std::vector<PathSample>& samples, double risk);

}  // namespace riskpath
