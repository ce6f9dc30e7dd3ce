#pragma once
// The risk point's artificial potential field and the path risk integral (paper §4).

#include <optional>

#include "riskpath/geometry/vec2.hpp"

namespace riskpath {

class AvoidancePath;
class BezierCurve;

/// How the distance K in exp(-alpha K) is measured.
enum class RiskDistance {
  edge,    ///< K = |p - r| - R_V, edge of the vehicle circle to the risk centre (paper's text; default)
  center,  ///< K = |p - r|, centre to centre (reproduces the paper's published 20.4684)
};

/// A risk point: P_risk(p) = peak * exp(-decay * K(p)).
/// The enum value's scenario name ("edge", "center").
const char* to_string(RiskDistance distance);

struct RiskPoint {
  Vec2 position;       ///< risk centre, m, path frame
  double peak = 1.0;   ///< A, > 0; default 1 (paper)
  double decay = 0.02; ///< alpha, 1/m, > 0; default 0.02 (paper §6)
  /// Keep-out radius, m, > 0: the path keeps farther than this from the centre, and K of the edge
  /// convention is measured from it. Default: the vehicle's radius_m (R_V, paper §3).
  std::optional<double> radius_m;
};

class RiskField {
 public:
  /// `vehicle_radius_m` is R_V (used by RiskDistance::edge). Throws Error on non-positive inputs.
  RiskField(const RiskPoint& risk, double vehicle_radius_m, RiskDistance distance);

  const RiskPoint& risk() const { return risk_; }
  RiskDistance distance_convention() const { return distance_; }

  /// P_risk at p (dimension of A).
  double value(Vec2 p) const;
  /// Line integral of P_risk along the curve, integral P_risk ds (dimension of A times m).
  double path_risk(const BezierCurve& curve) const;
  /// Path risk P_path of the whole avoidance path (paper Formula 25).
  double path_risk(const AvoidancePath& path) const;

 private:
  RiskPoint risk_;
  double vehicle_radius_m_;
  RiskDistance distance_;
  double scale_;  // peak, times exp(decay R_V) for edge distance
};

}  // namespace riskpath
