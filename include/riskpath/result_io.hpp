#pragma once
// Outputs: result JSON, waypoint CSV, RFC 7946 GeoJSON, and files written whole or not at all.

#include <filesystem>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "riskpath/planner.hpp"
#include "riskpath/scenario.hpp"

namespace riskpath {

struct OutputOptions {
  double spacing_m = 0.1;  ///< waypoint spacing along the path, m, > 0; default 0.1
};

/// A number for JSON: null where it is not finite (JSON has no NaN or infinity).
nlohmann::json number_or_null(double value);

/// The `frame` key of every result: the path frame's origin and direction in the scenario's frame.
nlohmann::json frame_json(const Scenario& scenario);
/// The `limits` key of every result: the vehicle's limits (k_max, heading, R_V, a_y, v, model).
nlohmann::json limits_json(const Vehicle& vehicle);

/// The result JSON of a plan (keys in the README). Infeasible plans carry no path.
nlohmann::json plan_to_json(const Scenario& scenario, const PlanResult& result, const OutputOptions& options);
/// The result JSON of one given curve (`riskpath evaluate`): the plan keys without `optimizer`.
nlohmann::json evaluation_to_json(const Scenario& scenario, const AvoidanceParams& params,
                                  const OutputOptions& options);
/// Waypoints as CSV: s,x,y,heading_deg,curvature (+ lon_deg,lat_deg for geodetic scenarios).
std::string waypoints_csv(const Scenario& scenario, const AvoidancePath& path, const OutputOptions& options);
/// GeoJSON FeatureCollection: the path LineString ([lon, lat]), the global path, the risk points.
/// Throws Error for local scenarios (GeoJSON is WGS84 lon/lat by definition).
nlohmann::json path_geojson(const Scenario& scenario, const AvoidancePath& path, const OutputOptions& options);

/// Writes `content` to a temporary file beside `file`, then renames it over `file`: the file is
/// written whole or not at all. Throws Error on failure.
void write_file_atomic(const std::filesystem::path& file, std::string_view content);

}  // namespace riskpath
