#pragma once
// Vehicle limits (paper §3, docs/model.md §3): curvature limit, equivalent circle, heading limit.

#include <numbers>
#include <optional>

namespace riskpath {

/// How the curvature limit follows from the lateral-acceleration limit.
enum class CurvatureModel {
  lateral_accel,  ///< k_max = a_y,max / v^2: consistent with the bicycle model (default)
  paper,          ///< k_max = tan(delta) / L with delta = a_y,max L / v^2 (paper §3; applies tan twice)
};

/// The enum value's scenario name ("lateral_accel", "paper").
const char* to_string(CurvatureModel model);

constexpr double standard_gravity_mps2 = 9.80665;
constexpr double min_speed_mps = 1e-3;  ///< slowest speed accepted, m/s
constexpr double max_speed_mps = 1e3;   ///< fastest speed accepted, m/s

/// A vehicle's parameters. SI units; plain struct with defaults (the paper's §6 vehicle, g = 9.80665).
struct Vehicle {
  double wheelbase_m = 3.0;  ///< L, m, > 0; default 3.0
  double max_lateral_accel_mps2 = 0.4 * standard_gravity_mps2;  ///< a_y,max, m/s^2, > 0; default 0.4 g
  double speed_mps = 4.0;  ///< v during the avoidance, m/s, [1e-3, 1e3]; default 4.0
  double radius_m = 2.7;   ///< R_V, equivalent-circle radius, m, > 0; default 2.7
  double max_heading_rad = std::numbers::pi / 4;  ///< heading limit, rad, in (0, pi/2); default 45 deg
  CurvatureModel curvature_model = CurvatureModel::lateral_accel;  ///< default lateral_accel
  double max_steer_rad = std::numbers::pi / 4;  ///< front-wheel angle limit delta_max, rad, in (0, pi/2); default 45 deg
  /// If set, the curvature limit in 1/m (> 0), replacing the kinematic value (no steering cap).
  std::optional<double> max_curvature;
  /// If set, the fastest the front-wheel angle delta = atan(L k) may turn, |d delta / dt|, rad/s
  /// (> 0): at speed v the path's |d delta / ds| <= this / v (docs/model.md §3.4). Default none.
  std::optional<double> max_steer_rate_rad_s;
};

/// Throws Error naming the first field out of range.
void validate(const Vehicle& vehicle);

/// Front-wheel angle the curvature model asks for at the lateral-acceleration limit, rad, before
/// the steering cap: paper: a L / v^2; lateral_accel: atan(a L / v^2).
double steer_at_lateral_limit(const Vehicle& vehicle);

/// The path-curvature limit k_max, 1/m: the curvature model's value capped by tan(delta_max)/L,
/// or `max_curvature` when given. For a valid vehicle (validate()).
double max_curvature(const Vehicle& vehicle);

/// The largest |d delta / ds| a path may ask of the steering, rad/m: max_steer_rate_rad_s / v; 0
/// where the vehicle has no steering-rate limit.
double max_steer_change_per_m(const Vehicle& vehicle);

/// Lateral acceleration v^2 |k| a path of curvature k implies at the vehicle's speed, m/s^2.
double lateral_accel(const Vehicle& vehicle, double curvature);

}  // namespace riskpath
