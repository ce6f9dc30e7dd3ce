#include "riskpath/io/result_io.hpp"

#include <array>
#include <cmath>
#include <numbers>
#include <optional>
#include <vector>

#include <fmt/format.h>

#include "riskpath/error.hpp"
#include "riskpath/model/vehicle.hpp"
#include "riskpath/units.hpp"

namespace riskpath {
namespace {

using nlohmann::json;

constexpr double road_spacing_m = 1.0;  // the road as a polyline in results and GeoJSON

json xy(Vec2 p) { return json::array({number_or_null(p.x), number_or_null(p.y)}); }

json lon_lat(GeoPoint p) { return json::array({number_or_null(p.lon_deg), number_or_null(p.lat_deg)}); }

/// The scenario's geodetic frame; throws Error for local scenarios, which have no lon/lat.
const GeoFrame& require_geo(const Scenario& scenario) {
  if (!scenario.geo) {
    throw Error(fmt::format("{}: GeoJSON needs a geodetic scenario (frame: geodetic)", scenario.source));
  }
  return *scenario.geo;
}

json one_risk_json(const Scenario& scenario, const RiskPoint& risk) {
  json out = {{"position", xy(risk.position)}, {"peak", number_or_null(risk.peak)}, {"decay", number_or_null(risk.decay)}};
  if (scenario.geo) out["position_geodetic"] = lon_lat(scenario.geo->from_path(risk.position));
  return out;
}

/// `risk` (the one risk and the distance convention) for the paper's planner, or `risks` (each
/// with its keep-out radius) and `risk_distance` for the chain's (needs_chain).
void add_risks(json& out, const Scenario& scenario) {
  const PlanningProblem& problem = scenario.problem;
  if (!needs_chain(problem)) {
    json risk = one_risk_json(scenario, problem.risks.front());
    risk["distance"] = to_string(problem.risk_distance);
    out["risk"] = std::move(risk);
    return;
  }
  json risks = json::array();
  for (const RiskPoint& r : problem.risks) {
    json risk = one_risk_json(scenario, r);
    risk["radius_m"] = number_or_null(keep_out_m(r, problem.vehicle));
    risks.push_back(std::move(risk));
  }
  out["risks"] = std::move(risks);
  out["risk_distance"] = to_string(problem.risk_distance);
}

/// The keys every result has, path or not: status, frame, limits, risk.
json result_context(const Scenario& scenario, bool ok) {
  json out = context_json(scenario);
  out["status"] = ok ? "ok" : "infeasible";
  return out;
}

json metrics_json(const Evaluation& evaluation) {
  const PathMetrics& m = evaluation.metrics;
  json violations = json::array();
  for (const Violation& v : evaluation.violations) {
    json entry = {{"limit", v.limit}, {"value", number_or_null(v.value)}, {"bound", number_or_null(v.bound)}, {"message", v.describe()}};
    if (v.risk >= 0) entry["risk"] = v.risk;
    violations.push_back(std::move(entry));
  }
  return {{"risk", number_or_null(m.risk)},
          {"length_m", number_or_null(m.length_m)},
          {"travel_time_s", number_or_null(m.travel_time_s)},
          {"max_curvature", number_or_null(m.max_curvature)},
          {"max_lateral_accel_mps2", number_or_null(m.max_lateral_accel_mps2)},
          {"max_heading_deg", number_or_null(to_deg(m.max_heading_rad))},
          {"min_distance_m", number_or_null(m.min_distance_m)},
          {"max_steer_rate_deg_s", number_or_null(to_deg(m.max_steer_rate_rad_s))},
          {"feasible", evaluation.feasible()},
          {"violations", std::move(violations)}};
}

void check_spacing(const OutputOptions& options) { require_greater(options.spacing_field, options.spacing_m, 0.0); }

/// The samples of `path` (AvoidancePath, KnotChain) every options.spacing_m, at most
/// max_output_waypoints of them.
template <class Path>
std::vector<PathSample> samples_of(const Path& path, const OutputOptions& options) {
  check_spacing(options);
  const double length = path.length();
  if (!(length / options.spacing_m + 2.0 <= max_output_waypoints)) {
    throw Error(fmt::format("{} = {} m: a {:.6g} m path would give more than {:.0f} waypoints; use a spacing of at least "
                            "{:.3g} m",
                            options.spacing_field, options.spacing_m, length, max_output_waypoints,
                            length / (max_output_waypoints - 2.0)));
  }
  return path.sample(options.spacing_m);
}

}  // namespace

std::vector<PathSample> output_samples(const AvoidancePath& path, const OutputOptions& options) {
  return samples_of(path, options);
}
std::vector<PathSample> output_samples(const KnotChain& chain, const std::optional<Road>& road, const OutputOptions& options) {
  if (!road) return samples_of(chain, options);
  check_spacing(options);
  std::vector<PathSample> samples = chain.sample_on(*road, options.spacing_m);
  if (!(static_cast<double>(samples.size()) <= max_output_waypoints)) {
    throw Error(fmt::format("{} = {} m: a {:.6g} m path would give more than {:.0f} waypoints; use a larger spacing",
                            options.spacing_field, options.spacing_m, samples.back().s, max_output_waypoints));
  }
  return samples;
}

std::vector<ScenarioWaypoint> scenario_waypoints(const Scenario& scenario, const std::vector<PathSample>& samples) {
  const double speed = scenario.problem.vehicle.speed_mps;
  // The path frame's +X in the scenario's: the global path's heading, or (geodetic) CCW from east.
  const double turn = scenario.geo ? to_rad(90.0 - scenario.geo->azimuth_deg()) : scenario.plane.heading_rad;
  std::vector<ScenarioWaypoint> out;
  for (const PathSample& p : samples) {
    ScenarioWaypoint w;
    w.s = p.s, w.curvature = p.curvature, w.t_s = p.s / speed, w.speed_mps = speed;
    w.position = scenario.geo ? scenario.geo->east_north(p.position) : scenario.plane.from_path(p.position);
    w.yaw_rad = std::remainder(p.yaw_rad() + turn, 2.0 * std::numbers::pi);
    if (scenario.geo) w.geo = scenario.geo->from_path(p.position);
    w.road = p.road;
    out.push_back(w);
  }
  return out;
}

json ros_path_json(const Scenario& scenario, const std::vector<PathSample>& samples, const std::string& frame_id) {
  const auto stamp = [](double t_s) {  // nanosec in [0, 1e9), as builtin_interfaces/Time
    const std::int64_t ns = std::llround(t_s * 1e9);
    return json{{"sec", ns / 1'000'000'000}, {"nanosec", ns % 1'000'000'000}};
  };
  json poses = json::array();
  for (const ScenarioWaypoint& w : scenario_waypoints(scenario, samples)) {
    poses.push_back({{"header", {{"frame_id", frame_id}, {"stamp", stamp(w.t_s)}}},
                     {"pose",
                      {{"position", {{"x", w.position.x}, {"y", w.position.y}, {"z", 0.0}}},
                       {"orientation", {{"x", 0.0}, {"y", 0.0}, {"z", std::sin(0.5 * w.yaw_rad)}, {"w", std::cos(0.5 * w.yaw_rad)}}}}}});
  }
  return {{"header", {{"frame_id", frame_id}, {"stamp", stamp(0.0)}}}, {"poses", std::move(poses)}};
}

namespace {

/// A waypoint's road station, where the global path bends: road_s_m and offset_m.
void add_station(json& waypoint, const std::optional<RoadStation>& road) {
  if (!road) return;
  waypoint["road_s_m"] = number_or_null(road->s_m);
  waypoint["offset_m"] = number_or_null(road->offset_m);
}

json waypoints_json(const Scenario& scenario, const std::vector<PathSample>& samples, WaypointFrame frame) {
  json out = json::array();
  if (frame == WaypointFrame::scenario) {
    for (const ScenarioWaypoint& w : scenario_waypoints(scenario, samples)) {
      json j = {{"s", number_or_null(w.s)},         {"x", number_or_null(w.position.x)},
                {"y", number_or_null(w.position.y)}, {"yaw_rad", number_or_null(w.yaw_rad)},
                {"curvature", number_or_null(w.curvature)}, {"t_s", number_or_null(w.t_s)},
                {"speed_mps", number_or_null(w.speed_mps)}};
      if (w.geo) j["lon_deg"] = number_or_null(w.geo->lon_deg), j["lat_deg"] = number_or_null(w.geo->lat_deg);
      add_station(j, w.road);
      out.push_back(std::move(j));
    }
    return out;
  }
  for (const PathSample& p : samples) {
    json w = {{"s", number_or_null(p.s)},
              {"x", number_or_null(p.position.x)},
              {"y", number_or_null(p.position.y)},
              {"heading_deg", number_or_null(to_deg(p.heading))},
              {"curvature", number_or_null(p.curvature)}};
    if (scenario.geo) {
      const GeoPoint g = scenario.geo->from_path(p.position);
      w["lon_deg"] = number_or_null(g.lon_deg);
      w["lat_deg"] = number_or_null(g.lat_deg);
    }
    add_station(w, p.road);
    out.push_back(std::move(w));
  }
  return out;
}

json points_json(const Scenario& scenario, const std::vector<Vec2>& points, json& geodetic) {
  json out = json::array();
  for (Vec2 p : points) {
    out.push_back(xy(p));
    if (scenario.geo) geodetic.push_back(lon_lat(scenario.geo->from_path(p)));
  }
  return out;
}

/// Adds the keys of a path to `out`: its control points (`control`, those of the paper's curve,
/// or one list per segment of a chain, with `control_geodetic` beside them where geodetic), its
/// params, metrics and waypoints.
void add_path(json& out, const Scenario& scenario, json control, json control_geodetic, json params,
              const Evaluation& evaluation, const std::vector<PathSample>& samples, const OutputOptions& options) {
  out["control_points"] = std::move(control);
  if (scenario.geo) out["control_points_geodetic"] = std::move(control_geodetic);
  out["params"] = std::move(params);
  out["metrics"] = metrics_json(evaluation);
  out["waypoints_frame"] = options.frame == WaypointFrame::scenario ? "scenario" : "path";
  out["waypoints"] = waypoints_json(scenario, samples, options.frame);
}

void add_path(json& out, const Scenario& scenario, const AvoidanceParams& params, const Evaluation& evaluation,
              const OutputOptions& options) {
  const AvoidancePath path = path_of(scenario.problem, params);
  const std::array<Vec2, 11> points = path.control_points();
  json geodetic = json::array();
  json control = points_json(scenario, {points.begin(), points.end()}, geodetic);
  add_path(out, scenario, std::move(control), std::move(geodetic), params_json(params), evaluation,
           output_samples(path, options), options);
}

void add_chain(json& out, const Scenario& scenario, const ChainParams& params, const Evaluation& evaluation,
               const OutputOptions& options) {
  const KnotChain chain = ChainFitness(scenario.problem).chain(params);
  json control = json::array(), geodetic = json::array();
  for (std::size_t i = 0; i + 1 < chain.knots().size(); ++i) {
    json segment_geodetic = json::array();
    control.push_back(points_json(scenario, chain.segments()[i].control_points(), segment_geodetic));
    geodetic.push_back(std::move(segment_geodetic));
  }
  json knots = json::array();
  for (const Knot& k : chain.knots()) knots.push_back({{"x_m", number_or_null(k.x_m)}, {"offset_m", number_or_null(k.offset_m)}});
  out["chain"] = {{"knots", std::move(knots)}};
  if (scenario.problem.road) out["chain"]["frame"] = "frenet";  // knots and control points: (s, d) along the road
  add_path(out, scenario, std::move(control), std::move(geodetic), chain_params_json(params), evaluation,
           output_samples(chain, scenario.problem.road, options), options);
}

json optimizer_json(const Scenario& scenario, const OptimizerResult& result) {
  json history = json::array();
  for (const GenerationRecord& g : result.history) {
    history.push_back(g.best_violation == 0.0 ? number_or_null(g.best_objective) : json(nullptr));
  }
  const OptimizerSettings& settings = scenario.optimizer;
  json out = {{"algorithm", to_string(settings.algorithm)}, {"seed", settings.iga.seed}};
  if (settings.algorithm == Algorithm::fast) {
    out["samples"] = settings.fast.samples;
    out["starts"] = settings.fast.starts;
  } else {
    out["population"] = settings.iga.population;
  }
  out["generations"] = result.generations;
  out["evaluations"] = result.evaluations;
  out["converged"] = result.converged;
  out["history"] = std::move(history);
  return out;
}


/// A GeoJSON position [lon, lat] to 6 decimals (~0.1 m; RFC 7946 §11.2).
json geojson_position(GeoPoint p) {
  const auto six = [](double deg) { return number_or_null(std::round(deg * 1e6) / 1e6); };
  return json::array({six(p.lon_deg), six(p.lat_deg)});
}

/// A LineString of `points`, or where it crosses the antimeridian (a step of more than 180 deg in
/// longitude) a MultiLineString cut at ±180 deg, the latitude interpolated (RFC 7946 §3.1.9).
json geojson_line(const std::vector<GeoPoint>& points) {
  json parts = json::array();
  json part = json::array();
  for (std::size_t i = 0; i < points.size(); ++i) {
    const GeoPoint p = points[i];
    if (i > 0 && std::abs(p.lon_deg - points[i - 1].lon_deg) > 180.0) {
      const GeoPoint a = points[i - 1];
      const double edge = a.lon_deg > 0.0 ? 180.0 : -180.0;
      const double unwrapped = p.lon_deg + (edge > 0.0 ? 360.0 : -360.0);
      const double t = (edge - a.lon_deg) / (unwrapped - a.lon_deg);
      const double lat = a.lat_deg + t * (p.lat_deg - a.lat_deg);
      part.push_back(geojson_position({edge, lat}));
      parts.push_back(std::move(part));
      part = json::array({geojson_position({-edge, lat})});
    }
    part.push_back(geojson_position(p));
  }
  parts.push_back(std::move(part));
  if (parts.size() == 1) return {{"type", "LineString"}, {"coordinates", std::move(parts[0])}};
  return {{"type", "MultiLineString"}, {"coordinates", std::move(parts)}};
}

/// The result JSON of a plan of either family (PlanResult, ChainPlanResult): the path where
/// planned (`add_path`), else the reasons, the closest candidate (its params `closest_params` and
/// metrics: by how much it breaks each limit) and the proof where one exists; then the optimiser.
template <class Result, class AddPath>
json plan_json(const Scenario& scenario, const Result& result, json closest_params, const AddPath& add_path,
               const OutputOptions& options) {
  check_spacing(options);
  const bool planned = result.status == PlanStatus::planned;
  json out = result_context(scenario, planned);
  if (planned) {
    add_path(out);
  } else {
    out["reasons"] = result.reasons;
    out["closest"] = {{"params", std::move(closest_params)}, {"metrics", metrics_json(result.evaluation)}};
    if (!result.argument.empty()) out["argument"] = result.argument;
  }
  out["optimizer"] = optimizer_json(scenario, result.optimizer);
  out["runtime_ms"] = number_or_null(result.runtime_ms);
  return out;
}

}  // namespace

json number_or_null(double value) { return std::isfinite(value) ? json(value) : json(nullptr); }

json params_json(const AvoidanceParams& params) {
  return {{"x1", number_or_null(params.x1)},
          {"x2", number_or_null(params.x2)},
          {"x3", number_or_null(params.x3)},
          {"x4", number_or_null(params.x4)},
          {"h", number_or_null(params.h)}};
}

json context_json(const Scenario& scenario) {
  json out = {{"frame", frame_json(scenario)}, {"limits", limits_json(scenario.problem.vehicle)}};
  add_risks(out, scenario);
  if (scenario.problem.road) {
    json geodetic = json::array();
    out["global_path"] = points_json(scenario, scenario.problem.road->polyline(road_spacing_m), geodetic);
    if (scenario.geo) out["global_path_geodetic"] = std::move(geodetic);
  }
  if (!scenario.problem.start_state.on_global_path()) out["start_state"] = start_state_json(scenario.problem.start_state);
  return out;
}

json start_state_json(const StartState& state) {
  return {{"offset_m", number_or_null(state.offset_m)},
          {"heading_deg", number_or_null(to_deg(state.heading_rad))},
          {"curvature", number_or_null(state.curvature)}};
}

json frame_json(const Scenario& scenario) {
  if (scenario.geo) {
    const GeoPoint origin = scenario.geo->origin();
    return {{"type", to_string(Frame::geodetic)},
            {"origin", {{"lon_deg", number_or_null(origin.lon_deg)}, {"lat_deg", number_or_null(origin.lat_deg)}}},
            {"azimuth_deg", number_or_null(scenario.geo->azimuth_deg())}};
  }
  return {{"type", to_string(Frame::local)},
          {"origin", xy(scenario.plane.origin)},
          {"heading_deg", number_or_null(scenario.heading_deg)}};
}

json limits_json(const Vehicle& vehicle) {
  json limits = {{"max_curvature", number_or_null(max_curvature(vehicle))},
                 {"max_heading_deg", number_or_null(to_deg(vehicle.max_heading_rad))},
                 {"radius_m", number_or_null(vehicle.radius_m)},
                 {"max_lateral_accel_mps2", number_or_null(vehicle.max_lateral_accel_mps2)},
                 {"speed_mps", number_or_null(vehicle.speed_mps)},
                 {"curvature_model", to_string(vehicle.curvature_model)}};
  if (vehicle.max_steer_rate_rad_s) limits["max_steer_rate_deg_s"] = number_or_null(to_deg(*vehicle.max_steer_rate_rad_s));
  return limits;
}

json chain_params_json(const ChainParams& params) {
  json offsets = json::array(), shapes = json::array();
  for (double h : params.offsets_m) offsets.push_back(number_or_null(h));
  for (const SegmentShape& s : params.shapes)
    shapes.push_back({{"p1", number_or_null(s.p1)}, {"p2", number_or_null(s.p2)}, {"p3", number_or_null(s.p3)}, {"p4", number_or_null(s.p4)}});
  return {{"offsets_m", std::move(offsets)}, {"shapes", std::move(shapes)}, {"exit_length_m", number_or_null(params.exit_length_m)}};
}

json chain_plan_to_json(const Scenario& scenario, const ChainPlanResult& result, const OutputOptions& options) {
  return plan_json(scenario, result, chain_params_json(result.params),
                   [&](json& out) { add_chain(out, scenario, result.params, result.evaluation, options); }, options);
}

json chain_evaluation_to_json(const Scenario& scenario, const ChainParams& params, const Evaluation& evaluation,
                              const OutputOptions& options) {
  check_spacing(options);
  json out = result_context(scenario, evaluation.feasible());
  add_chain(out, scenario, params, evaluation, options);
  return out;
}

json plan_to_json(const Scenario& scenario, const PlanResult& result, const OutputOptions& options) {
  return plan_json(scenario, result, params_json(result.params),
                   [&](json& out) { add_path(out, scenario, result.params, result.evaluation, options); }, options);
}

json evaluation_to_json(const Scenario& scenario, const AvoidanceParams& params, const OutputOptions& options) {
  check_spacing(options);
  return evaluation_to_json(scenario, params, Fitness(scenario.problem).evaluate(params), options);
}

json evaluation_to_json(const Scenario& scenario, const AvoidanceParams& params, const Evaluation& evaluation,
                        const OutputOptions& options) {
  check_spacing(options);
  json out = result_context(scenario, evaluation.feasible());
  add_path(out, scenario, params, evaluation, options);
  return out;
}

std::string waypoints_csv(const Scenario& scenario, const std::vector<PathSample>& samples, WaypointFrame frame) {
  const std::string geo_columns = scenario.geo ? ",lon_deg,lat_deg" : "";
  const std::string road_columns = scenario.problem.road ? ",road_s_m,offset_m" : "";
  const auto station = [](const std::optional<RoadStation>& road) {
    return road ? fmt::format(",{},{}", road->s_m, road->offset_m) : std::string();
  };
  if (frame == WaypointFrame::scenario) {
    std::string out = "s,x,y,yaw_rad,curvature,t_s,speed_mps" + geo_columns + road_columns + "\n";
    for (const ScenarioWaypoint& w : scenario_waypoints(scenario, samples)) {
      out += fmt::format("{},{},{},{},{},{},{}", w.s, w.position.x, w.position.y, w.yaw_rad, w.curvature, w.t_s, w.speed_mps);
      if (w.geo) out += fmt::format(",{},{}", w.geo->lon_deg, w.geo->lat_deg);
      out += station(w.road) + '\n';
    }
    return out;
  }
  std::string out = "s,x,y,heading_deg,curvature" + geo_columns + road_columns + "\n";
  for (const PathSample& p : samples) {
    out += fmt::format("{},{},{},{},{}", p.s, p.position.x, p.position.y, to_deg(p.heading), p.curvature);
    if (scenario.geo) {
      const GeoPoint g = scenario.geo->from_path(p.position);
      out += fmt::format(",{},{}", g.lon_deg, g.lat_deg);
    }
    out += station(p.road) + '\n';
  }
  return out;
}

json path_geojson(const Scenario& scenario, const std::vector<PathSample>& samples, double risk) {
  const GeoFrame& geo = require_geo(scenario);
  std::vector<GeoPoint> line;
  for (const PathSample& p : samples) line.push_back(geo.from_path(p.position));
  const PlanningProblem& problem = scenario.problem;
  auto feature = [](json geometry, json properties) {
    return json{{"type", "Feature"}, {"geometry", std::move(geometry)}, {"properties", std::move(properties)}};
  };
  json features = json::array();
  const double length = samples.empty() ? 0.0 : samples.back().s;
  features.push_back(feature(geojson_line(line), {{"name", "avoidance_path"},
                                                  {"length_m", number_or_null(length)},
                                                  {"risk", number_or_null(risk)},
                                                  {"risk_distance", to_string(problem.risk_distance)}}));
  std::vector<GeoPoint> road;
  if (problem.road) {
    for (Vec2 p : problem.road->polyline(road_spacing_m)) road.push_back(geo.from_path(p));
  } else {
    const double x_end = samples.empty() ? 0.0 : samples.back().position.x;
    road = {geo.from_path({0.0, 0.0}), geo.from_path({x_end, 0.0})};
  }
  features.push_back(feature(geojson_line(road), {{"name", "global_path"}}));
  for (const RiskPoint& r : problem.risks) {
    features.push_back(feature({{"type", "Point"}, {"coordinates", geojson_position(geo.from_path(r.position))}},
                               {{"name", "risk"},
                                {"peak", number_or_null(r.peak)},
                                {"decay", number_or_null(r.decay)},
                                {"radius_m", number_or_null(keep_out_m(r, problem.vehicle))}}));
  }
  return {{"type", "FeatureCollection"}, {"features", std::move(features)}};
}

}  // namespace riskpath
