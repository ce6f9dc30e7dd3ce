#pragma once
// Bezier curves of any degree (paper §2.3): point, derivatives, signed curvature, heading,
// arc length, and the exact extrema of curvature, heading and distance to a point.

#include <vector>

#include "riskpath/geometry/vec2.hpp"

namespace riskpath {

/// Where on a curve an extremum lies and its value.
struct CurveExtremum {
  double u = 0.0;      ///< curve parameter, [0, 1]
  double value = 0.0;  ///< the extremal value (unit of the quantity)
};

/// A point sampled along a curve at a given arc length.
struct ArcSample {
  double s = 0.0;  ///< arc length from the curve's start, m
  double u = 0.0;  ///< curve parameter, [0, 1]
};

/// B(u) = sum_i C(n,i) (1-u)^(n-i) u^i P_i, u in [0, 1] (paper Formula 2).
class BezierCurve {
 public:
  /// At least two control points (degree >= 1), all finite; throws Error otherwise.
  explicit BezierCurve(std::vector<Vec2> control_points);

  int degree() const { return static_cast<int>(points_.size()) - 1; }
  const std::vector<Vec2>& control_points() const { return points_; }

  Vec2 point(double u) const;              ///< B(u), m
  Vec2 derivative(double u) const;         ///< dB/du, m
  Vec2 second_derivative(double u) const;  ///< d2B/du2, m
  double speed(double u) const;            ///< |dB/du|, m
  /// Signed curvature k = (x'y'' - y'x'') / (x'^2 + y'^2)^(3/2), 1/m (paper Formula 5);
  /// +infinity where the speed vanishes and the curve turns.
  double curvature(double u) const;
  /// Direction of travel atan2(y', x'), rad in (-pi, pi], relative to the frame's +X.
  double heading(double u) const;

  /// Arc length between u0 and u1, m (adaptive Gauss-Legendre/Kronrod, relative error ~1e-13).
  double arc_length(double u0 = 0.0, double u1 = 1.0) const;
  /// Parameter u at which the arc length from u = 0 equals s (0 <= s <= arc_length()).
  double parameter_at_length(double s) const;
  /// Samples at s = first_s, first_s + spacing, ... up to the arc length, then the end point;
  /// spacing in m, > 0; first_s in m, >= 0 (past the end: the end point only).
  std::vector<ArcSample> sample_by_arc_length(double spacing, double first_s = 0.0) const;

  /// The hodograph dB/du as a Bezier curve of degree n-1 (degree 0 not allowed: needs n >= 2).
  BezierCurve derivative_curve() const;

  /// max |k(u)| over [0, 1], 1/m: from the roots of dk/du (a polynomial condition), so narrow
  /// curvature spikes near a vanishing control leg are found (docs/model.md §2.4).
  CurveExtremum max_abs_curvature() const;
  /// max |heading(u)| over [0, 1], rad: at an end, an inflection (k = 0) or a reversal (y' = 0).
  CurveExtremum max_abs_heading() const;
  /// min |B(u) - p| over [0, 1], m.
  CurveExtremum min_distance_to(Vec2 p) const;
  /// d delta / ds, rad/m: how fast the front-wheel angle delta = atan(L k) of a kinematic bicycle
  /// of wheelbase `wheelbase_m` (> 0) that follows the curve changes per metre travelled,
  /// L (dk/ds) / (1 + (L k)^2) (docs/model.md §3.4); NaN where the curve stops (B' = 0).
  double steer_change(double u, double wheelbase_m) const;
  /// max |steer_change(u)| over [0, 1], rad/m: from 256 uniform samples and ladders of samples
  /// towards both ends (down to 2^-40 of u), each local maximum refined by Brent's method.
  CurveExtremum max_abs_steer_change(double wheelbase_m) const;

 private:
  void advance_to_length(double s, double lo, double total, double& u, double& length_at_u) const;

  std::vector<Vec2> points_;
  double scale_ = 1.0;    // a power of two near the curve's extent, m
  std::vector<Vec2> d1_;  // hodograph control points / scale_, degree n-1
  std::vector<Vec2> d2_;  // second hodograph / scale_, degree n-2 (empty for n = 1)
  std::vector<Vec2> d3_;  // third hodograph / scale_, degree n-3 (empty for n <= 2)
};

/// Reference evaluation by de Casteljau's algorithm (for tests and cross-checks).
Vec2 de_casteljau(const std::vector<Vec2>& control_points, double u);

}  // namespace riskpath
