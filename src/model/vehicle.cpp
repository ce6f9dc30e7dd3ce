#include "riskpath/model/vehicle.hpp"

#include <cmath>

#include <fmt/format.h>

#include "riskpath/error.hpp"

namespace riskpath {

void validate(const Vehicle& v) {
  require_greater("vehicle.wheelbase_m", v.wheelbase_m, 0.0);
  require_greater("vehicle.max_lateral_accel_mps2", v.max_lateral_accel_mps2, 0.0);
  // Bounded away from 0 (and from overflow) so that travel times and v^2 k stay finite: a speed of
  // 5e-312 m/s, found by fuzzing, made the travel time infinite.
  require_finite("vehicle.speed_mps", v.speed_mps);
  if (!(v.speed_mps >= min_speed_mps && v.speed_mps <= max_speed_mps))
    throw_field_error("vehicle.speed_mps", v.speed_mps, fmt::format("must be in [{}, {}]", min_speed_mps, max_speed_mps));
  require_greater("vehicle.radius_m", v.radius_m, 0.0);
  require_open_interval("vehicle.max_heading_rad", v.max_heading_rad, 0.0, std::numbers::pi / 2);
  require_open_interval("vehicle.max_steer_rad", v.max_steer_rad, 0.0, std::numbers::pi / 2);
  if (v.max_curvature) require_greater("vehicle.max_curvature", *v.max_curvature, 0.0);
  if (v.max_steer_rate_rad_s) {
    require_finite("vehicle.max_steer_rate_rad_s", *v.max_steer_rate_rad_s);
    require_greater("vehicle.max_steer_rate_rad_s", *v.max_steer_rate_rad_s, 0.0);
  }
}

double max_steer_change_per_m(const Vehicle& v) { return v.max_steer_rate_rad_s ? *v.max_steer_rate_rad_s / v.speed_mps : 0.0; }

double steer_at_lateral_limit(const Vehicle& v) {
  const double ratio = v.max_lateral_accel_mps2 * v.wheelbase_m / (v.speed_mps * v.speed_mps);
  return v.curvature_model == CurvatureModel::paper ? ratio : std::atan(ratio);
}

double max_curvature(const Vehicle& v) {
  if (v.max_curvature) return *v.max_curvature;
  const double steer = std::min(steer_at_lateral_limit(v), v.max_steer_rad);
  return std::tan(steer) / v.wheelbase_m;
}

double lateral_accel(const Vehicle& v, double curvature) { return v.speed_mps * v.speed_mps * std::abs(curvature); }

const char* to_string(CurvatureModel model) {
  switch (model) {
    case CurvatureModel::lateral_accel: return "lateral_accel";
    case CurvatureModel::paper: return "paper";
  }
  return "unknown";
}

}  // namespace riskpath
