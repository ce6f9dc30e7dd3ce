#pragma once
// Angles: radians inside, degrees only at the edges (scenario files, reports, messages).

#include <numbers>

namespace riskpath {

/// `rad` in degrees.
constexpr double to_deg(double rad) { return rad * 180.0 / std::numbers::pi; }

/// `deg` in radians.
constexpr double to_rad(double deg) { return deg * std::numbers::pi / 180.0; }

}  // namespace riskpath
