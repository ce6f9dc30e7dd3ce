#pragma once
// The avoidance path (paper §2.4): two quintic Bezier curves Q1 = P0..P5 and Q2 = P5..P10, Q2 the
// mirror image about the line x = x5 = x_risk of Q1 as it would start on the global path; in the
// path frame (origin at the start of the avoidance, +X along the global path, +Y 90 deg
// counter-clockwise from +X). Q1 may start off the global path (StartState, docs/model.md §2.5).

#include <array>
#include <vector>

#include "riskpath/geometry/bezier.hpp"
#include "riskpath/geometry/path_sample.hpp"
#include "riskpath/geometry/vec2.hpp"

namespace riskpath {

/// The five free variables (docs/model.md §2.2); all in m, path frame.
struct AvoidanceParams {
  double x1 = 0.0;  ///< abscissa of P1 (and, mirrored, P9)
  double x2 = 0.0;  ///< abscissa of P2 (P8)
  double x3 = 0.0;  ///< abscissa of P3 (P7)
  double x4 = 0.0;  ///< abscissa of P4 (P6)
  double h = 0.0;   ///< lateral offset of P3..P7; > 0 passes on the left (+Y), < 0 on the right
};

/// The vehicle's state where the path starts, relative to the global path (docs/model.md §2.5):
/// P0, P1 and P2 take it on, so that Q1 starts there with that heading and curvature. All 0 (the
/// default): the paper's start on the global path.
struct StartState {
  double offset_m = 0.0;     ///< lateral offset from the global path, m (> 0 left)
  double heading_rad = 0.0;  ///< heading relative to the global path, rad, in (-pi/2, pi/2) (> 0 left)
  double curvature = 0.0;    ///< signed path curvature, 1/m (> 0 turning left)
  bool on_global_path() const { return offset_m == 0.0 && heading_rad == 0.0 && curvature == 0.0; }
};

/// Where the path starts and where it is mirrored (paper Formula 13: x0 = x_start, x5 = x_risk).
struct PathAnchor {
  double x_start = 0.0;  ///< x0, m
  double x_mirror = 0.0;  ///< x5 = abscissa of the risk centre, m; > x_start
  StartState start;       ///< the state at P0; default on the global path
};

/// The ordinates of P0, P1 and P2 that give Q1 the anchor's start state, m (docs/model.md §2.5):
/// P1 on the tangent at P0, and P2 where k(0) = 4/5 (P1 - P0) x (P2 - P1) / |P1 - P0|^3 is the
/// state's curvature; all 0 on the global path. With p.x1 at a.x_start (out of order) all three
/// are the offset.
std::array<double, 3> start_ordinates(const PathAnchor& a, const AvoidanceParams& p);

class AvoidancePath {
 public:
  AvoidancePath(const PathAnchor& anchor, const AvoidanceParams& params);

  const PathAnchor& anchor() const { return anchor_; }
  const AvoidanceParams& params() const { return params_; }
  /// P0..P10 in the path frame, m.
  std::array<Vec2, 11> control_points() const;
  const BezierCurve& first() const { return first_; }    ///< Q1 = P0..P5
  const BezierCurve& second() const { return second_; }  ///< Q2 = P5..P10, the mirror of Q1

  /// Whether Q2 is Q1's mirror image (the start on the global path): then every extreme is Q1's.
  bool mirror_symmetric() const { return anchor_.start.on_global_path(); }
  /// Total length, m (twice Q1's where mirror_symmetric).
  double length() const;
  /// max |k| over the whole path, 1/m (u in [0, 2]: Q2 at u - 1).
  CurveExtremum max_abs_curvature() const;
  /// max |heading| over the whole path, rad; u in [0, 2] as above.
  CurveExtremum max_abs_heading() const;
  /// max |d delta / ds| over the whole path for a bicycle of wheelbase `wheelbase_m`, rad/m
  /// (BezierCurve::steer_change); u in [0, 2] as above.
  CurveExtremum max_abs_steer_change(double wheelbase_m) const;
  /// min distance from the path to p, m; u in [0, 2] as above.
  CurveExtremum min_distance_to(Vec2 p) const;
  /// Samples at fixed arc-length spacing (m, > 0), P0 and P10 included.
  std::vector<PathSample> sample(double spacing) const;

 private:
  PathAnchor anchor_;
  AvoidanceParams params_;
  BezierCurve first_;
  BezierCurve second_;
};

}  // namespace riskpath
