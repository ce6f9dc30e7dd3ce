#include "riskpath/io/simulation_io.hpp"

#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "riskpath/io/result_io.hpp"
#include "riskpath/units.hpp"

namespace riskpath {
namespace {

using nlohmann::json;

json optional_number(const std::optional<double>& value) { return value ? number_or_null(*value) : json(nullptr); }
json xy(Vec2 p) { return json::array({number_or_null(p.x), number_or_null(p.y)}); }
double wrapped_deg(double heading) { return to_deg(std::remainder(heading, 2.0 * std::numbers::pi)); }

json settings_json(const SimulationSettings& s, const Vehicle& vehicle) {
  return {{"dt_s", s.dt_s},
          {"integration", "exact arc per step, front-wheel angle held over the step"},
          {"duration_s", s.duration_s},
          {"start_before_m", s.start_before_m},
          {"tracker", to_string(s.tracker)},
          {"lookahead_m", s.pure_pursuit.lookahead_m},
          {"max_steer_deg", to_deg(vehicle.max_steer_rad)},
          {"max_steer_rate_deg_s", to_deg(s.max_steer_rate_rad_s)},
          {"planning_latency_s", s.planning_latency_s},
          {"clearance_margin_m", s.clearance_margin_m},
          {"replan_offset_m", s.replan_offset_m},
          {"replan_heading_deg", to_deg(s.replan_heading_rad)},
          {"rejoin_tolerance_m", s.rejoin_tolerance_m},
          {"rejoin_heading_deg", to_deg(s.rejoin_heading_rad)},
          {"brake_decel_mps2", s.brake_decel_mps2},
          {"run_out_m", s.run_out_m}};
}

json state_json(const BicycleState& state) {
  return {{"x", number_or_null(state.position.x)},
          {"y", number_or_null(state.position.y)},
          {"heading_deg", number_or_null(wrapped_deg(state.heading))},
          {"speed_mps", number_or_null(state.speed)},
          {"steer_deg", number_or_null(to_deg(state.steer))}};
}

json plan_json(const Scenario& scenario, const ReplanRecord& r) {
  json out = {{"trigger", to_string(r.trigger)},
              {"requested_t_s", number_or_null(r.requested_t_s)},
              {"t_s", number_or_null(r.t_s)},
              {"vehicle", state_json(r.state)},
              {"estimate", xy(r.estimate)},
              {"on_global_path", r.on_global_path},
              {"action", to_string(r.action)},
              {"reason", r.reason},
              {"status", nullptr}};
  if (scenario.geo) {
    const GeoPoint g = scenario.geo->from_path(r.estimate);
    out["estimate_geodetic"] = {g.lon_deg, g.lat_deg};
  }
  out["risk"] = r.risk;
  if (!r.plan && !r.chain) {
    if (r.action != ReplanAction::passed && r.on_global_path) out["status"] = "rejected";
    return out;
  }
  const Evaluation& evaluation = r.chain ? r.chain->evaluation : r.plan->evaluation;  // (the chain's where both ran)
  const PathMetrics& m = evaluation.metrics;
  out["status"] = to_string(r.chain ? r.chain->status : r.plan->status);
  out["x_start"] = number_or_null(r.x_start);
  out["frame_origin"] = xy(r.frame_origin);
  out["frame_heading_deg"] = number_or_null(to_deg(r.frame_heading_rad));
  out["start_state"] = start_state_json(r.start);
  if (!r.chain) {
    out["params"] = params_json(r.plan->params);
    const AvoidancePath path({0.0, r.estimate.x - r.x_start, r.start}, r.plan->params);
    json control = json::array();
    for (Vec2 c : path.control_points()) control.push_back(xy(c + Vec2{r.x_start, 0.0}));
    out["control_points"] = std::move(control);
  } else {
    out["params"] = chain_params_json(r.chain->params);
  }
  json planned = json::array();
  for (Vec2 e : r.estimates_planned) planned.push_back(xy(e));
  out["estimates_planned"] = std::move(planned);
  if (!r.path.empty()) {
    json path = json::array();
    for (Vec2 p : r.path) path.push_back(xy(p));
    out["path"] = std::move(path);
  }
  out["metrics"] = {{"risk", number_or_null(m.risk)},
                    {"length_m", number_or_null(m.length_m)},
                    {"max_curvature", number_or_null(m.max_curvature)},
                    {"max_lateral_accel_mps2", number_or_null(m.max_lateral_accel_mps2)},
                    {"max_heading_deg", number_or_null(to_deg(m.max_heading_rad))},
                    {"min_distance_to_estimate_m", number_or_null(m.min_distance_m)}};
  out["reasons"] = r.chain ? r.chain->reasons : r.plan->reasons;
  out["evaluations"] = (r.plan ? r.plan->optimizer.evaluations : 0) + (r.chain ? r.chain->optimizer.evaluations : 0);
  out["runtime_ms"] = number_or_null((r.plan ? r.plan->runtime_ms : 0.0) + (r.chain ? r.chain->runtime_ms : 0.0));
  if (r.plan && r.chain) out["paper_family"] = {{"status", to_string(r.plan->status)}, {"reasons", r.plan->reasons}};
  return out;
}

json summary_json(const SimulationSummary& s, double radius_m) {
  return {{"outcome", to_string(s.outcome)},
          {"detection_t_s", optional_number(s.detection_t_s)},
          {"plans_made", s.plans_made},
          {"min_distance_m", number_or_null(s.min_distance_m)},
          {"min_distance_t_s", number_or_null(s.min_distance_t_s)},
          {"radius_m", number_or_null(radius_m)},
          {"closest_risk", s.closest_risk},
          {"closest_keep_out_m", number_or_null(s.closest_keep_out_m)},
          {"clear", s.clear},
          {"max_cross_track_m", number_or_null(s.max_cross_track_m)},
          {"max_steer_deg", number_or_null(to_deg(s.max_steer_rad))},
          {"max_steer_rate_deg_s", number_or_null(to_deg(s.max_steer_rate_rad_s))},
          {"max_lateral_accel_mps2", number_or_null(s.max_lateral_accel_mps2)},
          {"lateral_accel_limit_mps2", number_or_null(s.lateral_accel_limit_mps2)},
          {"within_lateral_accel_limit", s.within_lateral_accel_limit},
          {"lateral_accel_excess_mps2", number_or_null(s.lateral_accel_excess_mps2)},
          {"planner_lateral_accel_limit_mps2", number_or_null(s.planner_lateral_accel_limit_mps2)},
          {"planned_max_lateral_accel_mps2", number_or_null(s.planned_max_lateral_accel_mps2)},
          {"rejoined", s.rejoined},
          {"offset_at_path_end_m", optional_number(s.offset_at_path_end_m)},
          {"heading_at_path_end_deg", s.heading_at_path_end_rad ? number_or_null(to_deg(*s.heading_at_path_end_rad)) : json(nullptr)},
          {"settled_after_m", optional_number(s.settled_after_m)},
          {"max_planning_ms", number_or_null(s.max_planning_ms)},
          {"total_planning_ms", number_or_null(s.total_planning_ms)},
          {"end_t_s", number_or_null(s.end_t_s)}};
}

}  // namespace

json simulation_to_json(const Scenario& scenario, const SimulationResult& result) {
  json plans = json::array();
  for (const ReplanRecord& r : result.plans) plans.push_back(plan_json(scenario, r));
  json trace = json::array();
  for (const TraceSample& a : result.trace) {
    json row = {{"t_s", number_or_null(a.t_s)},
                {"x", number_or_null(a.state.position.x)},
                {"y", number_or_null(a.state.position.y)},
                {"heading_deg", number_or_null(wrapped_deg(a.state.heading))},
                {"speed_mps", number_or_null(a.state.speed)},
                {"steer_deg", number_or_null(to_deg(a.state.steer))},
                {"s_m", number_or_null(a.station_m)},
                {"d_m", number_or_null(a.offset_m)},
                {"distance_m", number_or_null(a.distance_m)},
                {"cross_track_m", number_or_null(a.cross_track_m)},
                {"lateral_accel_mps2", number_or_null(a.lateral_accel_mps2)},
                {"path", a.plan >= 0 ? "avoidance" : "global"},
                {"plan", a.plan >= 0 ? json(a.plan) : json(nullptr)},
                {"braking", a.braking}};
    if (scenario.geo) {
      const GeoPoint g = scenario.geo->from_path(a.state.position);
      row["lon_deg"] = number_or_null(g.lon_deg);
      row["lat_deg"] = number_or_null(g.lat_deg);
    }
    trace.push_back(std::move(row));
  }
  json out = context_json(scenario);  // frame, limits, the risk or risks, the road where it bends
  out.erase("start_state");           // (the loop starts on the global path)
  out.update(json{{"sensor", {{"range_m", number_or_null(result.sensor_range_m)},
                      {"noise_m", number_or_null(scenario.sensor.noise_m)},
                      {"seed", scenario.sensor.seed}}},
          {"simulation", settings_json(scenario.simulation, scenario.problem.vehicle)},
          {"summary", summary_json(result.summary, scenario.problem.vehicle.radius_m)},
          {"plans", std::move(plans)},
          {"trace", std::move(trace)}});
  return out;
}

std::string trace_csv(const Scenario& scenario, const SimulationResult& result) {
  std::string out =
      "t_s,x,y,heading_deg,speed_mps,steer_deg,s_m,d_m,distance_m,cross_track_m,lateral_accel_mps2,path,plan,braking";
  out += scenario.geo ? ",lon_deg,lat_deg\n" : "\n";
  for (const TraceSample& a : result.trace) {
    out += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{}", a.t_s, a.state.position.x, a.state.position.y,
                       wrapped_deg(a.state.heading), a.state.speed, to_deg(a.state.steer), a.station_m, a.offset_m, a.distance_m,
                       a.cross_track_m, a.lateral_accel_mps2, a.plan >= 0 ? "avoidance" : "global",
                       a.plan >= 0 ? fmt::to_string(a.plan) : std::string(), a.braking ? 1 : 0);
    if (scenario.geo) {
      const GeoPoint g = scenario.geo->from_path(a.state.position);
      out += fmt::format(",{},{}", g.lon_deg, g.lat_deg);
    }
    out += '\n';
  }
  return out;
}

}  // namespace riskpath
