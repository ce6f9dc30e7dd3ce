#include "riskpath/result_io.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <numbers>
#include <optional>
#include <system_error>

#include <fmt/format.h>

#include "riskpath/error.hpp"
#include "riskpath/risk_field.hpp"
#include "riskpath/vehicle.hpp"

namespace riskpath {
namespace {

using nlohmann::json;

constexpr double deg_per_rad = 180.0 / std::numbers::pi;

/// A number for JSON: null where it is not finite (JSON has no NaN or infinity).
json number(double value) { return std::isfinite(value) ? json(value) : json(nullptr); }

json xy(Vec2 p) { return json::array({number(p.x), number(p.y)}); }

json lon_lat(GeoPoint p) { return json::array({number(p.lon_deg), number(p.lat_deg)}); }

/// The scenario's geodetic frame; throws Error for local scenarios, which have no lon/lat.
const GeoFrame& require_geo(const Scenario& scenario) {
  if (!scenario.geo) {
    throw Error(fmt::format("{}: GeoJSON needs a geodetic scenario (frame: geodetic)", scenario.source));
  }
  return *scenario.geo;
}

json risk_json(const Scenario& scenario) {
  const RiskPoint& risk = scenario.problem.risk;
  json out = {{"position", xy(risk.position)},
              {"peak", number(risk.peak)},
              {"decay", number(risk.decay)},
              {"distance", to_string(scenario.problem.risk_distance)}};
  if (scenario.geo) out["position_geodetic"] = lon_lat(scenario.geo->from_path(risk.position));
  return out;
}

/// The keys every result has, path or not: status, frame, limits, risk.
json context_json(const Scenario& scenario, bool ok) {
  return {{"status", ok ? "ok" : "infeasible"},
          {"frame", frame_json(scenario)},
          {"limits", limits_json(scenario.problem.vehicle)},
          {"risk", risk_json(scenario)}};
}

json metrics_json(const Evaluation& evaluation) {
  const PathMetrics& m = evaluation.metrics;
  json violations = json::array();
  for (const Violation& v : evaluation.violations) {
    violations.push_back(
        {{"limit", v.limit}, {"value", number(v.value)}, {"bound", number(v.bound)}, {"message", v.describe()}});
  }
  return {{"risk", number(m.risk)},
          {"length_m", number(m.length_m)},
          {"travel_time_s", number(m.travel_time_s)},
          {"max_curvature", number(m.max_curvature)},
          {"max_lateral_accel_mps2", number(m.max_lateral_accel_mps2)},
          {"max_heading_deg", number(m.max_heading_rad * deg_per_rad)},
          {"min_distance_m", number(m.min_distance_m)},
          {"feasible", evaluation.feasible()},
          {"violations", std::move(violations)}};
}

json waypoints_json(const Scenario& scenario, const AvoidancePath& path, const OutputOptions& options) {
  json out = json::array();
  for (const PathSample& p : path.sample(options.spacing_m)) {
    json w = {{"s", number(p.s)},
              {"x", number(p.position.x)},
              {"y", number(p.position.y)},
              {"heading_deg", number(p.heading * deg_per_rad)},
              {"curvature", number(p.curvature)}};
    if (scenario.geo) {
      const GeoPoint g = scenario.geo->from_path(p.position);
      w["lon_deg"] = number(g.lon_deg);
      w["lat_deg"] = number(g.lat_deg);
    }
    out.push_back(std::move(w));
  }
  return out;
}

json params_json(const AvoidanceParams& params) {
  return {{"x1", number(params.x1)},
          {"x2", number(params.x2)},
          {"x3", number(params.x3)},
          {"x4", number(params.x4)},
          {"h", number(params.h)}};
}

/// Adds the keys of a path (control points, params, metrics, waypoints) to `out`.
void add_path(json& out, const Scenario& scenario, const AvoidanceParams& params, const Evaluation& evaluation,
              const OutputOptions& options) {
  const AvoidancePath path(Fitness(scenario.problem).anchor(), params);
  const std::array<Vec2, 11> points = path.control_points();
  json control = json::array();
  for (Vec2 p : points) control.push_back(xy(p));
  out["control_points"] = std::move(control);
  if (scenario.geo) {
    json geodetic = json::array();
    for (Vec2 p : points) geodetic.push_back(lon_lat(scenario.geo->from_path(p)));
    out["control_points_geodetic"] = std::move(geodetic);
  }
  out["params"] = params_json(params);
  out["metrics"] = metrics_json(evaluation);
  out["waypoints"] = waypoints_json(scenario, path, options);
}

json optimizer_json(const Scenario& scenario, const OptimizerResult& result) {
  json history = json::array();
  for (const GenerationRecord& g : result.history) {
    history.push_back(g.best_violation == 0.0 ? number(g.best_objective) : json(nullptr));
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

void check_spacing(const OutputOptions& options) { require_greater("spacing_m", options.spacing_m, 0.0); }

}  // namespace

json number_or_null(double value) { return number(value); }

json frame_json(const Scenario& scenario) {
  if (scenario.geo) {
    const GeoPoint origin = scenario.geo->origin();
    return {{"type", to_string(Frame::geodetic)},
            {"origin", {{"lon_deg", number(origin.lon_deg)}, {"lat_deg", number(origin.lat_deg)}}},
            {"azimuth_deg", number(scenario.geo->azimuth_deg())}};
  }
  return {{"type", to_string(Frame::local)},
          {"origin", xy(scenario.plane.origin)},
          {"heading_deg", number(scenario.heading_deg)}};
}

json limits_json(const Vehicle& vehicle) {
  return {{"max_curvature", number(max_curvature(vehicle))},
          {"max_heading_deg", number(vehicle.max_heading_rad * deg_per_rad)},
          {"radius_m", number(vehicle.radius_m)},
          {"max_lateral_accel_mps2", number(vehicle.max_lateral_accel_mps2)},
          {"speed_mps", number(vehicle.speed_mps)},
          {"curvature_model", to_string(vehicle.curvature_model)}};
}

json plan_to_json(const Scenario& scenario, const PlanResult& result, const OutputOptions& options) {
  check_spacing(options);
  const bool planned = result.status == PlanStatus::planned;
  json out = context_json(scenario, planned);
  if (planned) {
    add_path(out, scenario, result.params, result.evaluation, options);
  } else {
    out["reasons"] = result.reasons;
    // The candidate that breaks the limits least, and by how much (its metrics' violations).
    out["closest"] = {{"params", params_json(result.params)}, {"metrics", metrics_json(result.evaluation)}};
  }
  out["optimizer"] = optimizer_json(scenario, result.optimizer);
  out["runtime_ms"] = number(result.runtime_ms);
  return out;
}

json evaluation_to_json(const Scenario& scenario, const AvoidanceParams& params, const OutputOptions& options) {
  check_spacing(options);
  const Evaluation evaluation = Fitness(scenario.problem).evaluate(params);
  json out = context_json(scenario, evaluation.feasible());
  add_path(out, scenario, params, evaluation, options);
  return out;
}

std::string waypoints_csv(const Scenario& scenario, const AvoidancePath& path, const OutputOptions& options) {
  check_spacing(options);
  std::string out = scenario.geo ? "s,x,y,heading_deg,curvature,lon_deg,lat_deg\n" : "s,x,y,heading_deg,curvature\n";
  for (const PathSample& p : path.sample(options.spacing_m)) {
    out += fmt::format("{},{},{},{},{}", p.s, p.position.x, p.position.y, p.heading * deg_per_rad, p.curvature);
    if (scenario.geo) {
      const GeoPoint g = scenario.geo->from_path(p.position);
      out += fmt::format(",{},{}", g.lon_deg, g.lat_deg);
    }
    out += '\n';
  }
  return out;
}

json path_geojson(const Scenario& scenario, const AvoidancePath& path, const OutputOptions& options) {
  const GeoFrame& geo = require_geo(scenario);
  check_spacing(options);
  const PlanningProblem& problem = scenario.problem;
  json line = json::array();
  for (const PathSample& p : path.sample(options.spacing_m)) line.push_back(lon_lat(geo.from_path(p.position)));
  const std::array<Vec2, 11> points = path.control_points();
  const double risk = RiskField(problem.risk, problem.vehicle.radius_m, problem.risk_distance).path_risk(path);

  auto feature = [](json geometry_type, json coordinates, json properties) {
    return json{{"type", "Feature"},
                {"geometry", {{"type", std::move(geometry_type)}, {"coordinates", std::move(coordinates)}}},
                {"properties", std::move(properties)}};
  };
  json features = json::array();
  features.push_back(feature("LineString", std::move(line),
                             {{"name", "avoidance_path"},
                              {"length_m", number(path.length())},
                              {"risk", number(risk)},
                              {"risk_distance", to_string(problem.risk_distance)}}));
  features.push_back(feature("LineString",
                             json::array({lon_lat(geo.from_path(points.front())), lon_lat(geo.from_path(points.back()))}),
                             {{"name", "global_path"}}));
  features.push_back(feature("Point", lon_lat(geo.from_path(problem.risk.position)),
                             {{"name", "risk"},
                              {"peak", number(problem.risk.peak)},
                              {"decay", number(problem.risk.decay)},
                              {"radius_m", number(problem.vehicle.radius_m)}}));
  return {{"type", "FeatureCollection"}, {"features", std::move(features)}};
}

void write_file_atomic(const std::filesystem::path& file, std::string_view content) {
  auto fail = [&](const std::string& reason) -> Error {
    return Error(fmt::format("{}: cannot write: {}", file.string(), reason));
  };
  if (file.filename().empty()) throw fail("not a file name");
  const std::filesystem::path dir = file.has_parent_path() ? file.parent_path() : std::filesystem::path(".");

  // O_EXCL on a name unique to this process and call: never clobbers another writer's temp file.
  static std::atomic<unsigned> counter{0};
  std::filesystem::path temp;
  int fd = -1;
  for (int attempt = 0; attempt < 100 && fd < 0; ++attempt) {
    temp = dir / fmt::format(".{}.{}.{}.tmp", file.filename().string(), ::getpid(), counter++);
    fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd < 0 && errno != EEXIST) throw fail(std::strerror(errno));
  }
  if (fd < 0) throw fail("no free temporary file name");

  std::optional<std::string> error;
  for (std::size_t done = 0; done < content.size() && !error;) {
    const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
    if (n < 0 && errno != EINTR) error = std::strerror(errno);
    if (n > 0) done += static_cast<std::size_t>(n);
  }
  if (::close(fd) != 0 && !error) error = std::strerror(errno);
  if (!error) {
    std::error_code ec;
    std::filesystem::rename(temp, file, ec);
    if (ec) error = ec.message();
  }
  if (error) {
    std::error_code ignored;
    std::filesystem::remove(temp, ignored);
    throw fail(*error);
  }
}

}  // namespace riskpath
