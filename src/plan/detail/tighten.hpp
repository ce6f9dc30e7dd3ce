#pragma once
// The planners' back-off (planner.cpp, chain_planner.cpp): limits tightened by what the exact
// report says a curve breaks, so that a polish against them lands inside the true ones.

#include <algorithm>

#include "riskpath/model/fitness.hpp"
#include "riskpath/model/vehicle.hpp"

namespace riskpath::detail {

/// Evaluations of the search towards feasibility (restore_feasibility) for the paper's five genes.
constexpr int restore_evaluations = 200;

/// Tightens each limit of `tight` (`original`, or `original` tightened before) that the curve of
/// metrics `m` breaks, by its excess over `original`'s and 1e-6 more: curvature, heading and the
/// steering rate.
inline void tighten_vehicle(Vehicle& tight, const Vehicle& original, const PathMetrics& m) {
  const double k_max = max_curvature(original);
  if (m.max_curvature > k_max)
    tight.max_curvature = max_curvature(tight) * std::min(1.0 - 1e-9, k_max / m.max_curvature * (1.0 - 1e-6));
  if (m.max_heading_rad > original.max_heading_rad)
    tight.max_heading_rad *= std::min(1.0 - 1e-9, original.max_heading_rad / m.max_heading_rad * (1.0 - 1e-6));
  if (const auto& rate = original.max_steer_rate_rad_s; rate && m.max_steer_rate_rad_s > *rate)
    *tight.max_steer_rate_rad_s *= std::min(1.0 - 1e-9, *rate / m.max_steer_rate_rad_s * (1.0 - 1e-6));
}

}  // namespace riskpath::detail
