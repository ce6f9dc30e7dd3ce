#pragma once
// A path past several risks (docs/model.md §12): a chain of quintic Bezier segments through knots,
// each knot a point where the path runs parallel to the global path with zero curvature, in the
// path frame (origin at the start of the avoidance, +X along the global path). Each segment is the
// paper's Q1 (§2.4) between two knots: P0..P2 at the first knot's offset, P3..P5 at the second's,
// so that heading and curvature are 0 at both ends and the chain is curvature-continuous. The first
// segment may start with a heading and a curvature (ChainStart): its P1 and P2 then take them on.

#include <vector>

#include "riskpath/geometry/path_sample.hpp"
#include "riskpath/geometry/bezier.hpp"
#include "riskpath/geometry/road.hpp"
#include "riskpath/geometry/vec2.hpp"

namespace riskpath {

/// Where a chain passes parallel to the global path with zero curvature.
struct Knot {
  double x_m = 0.0;       ///< abscissa, m, path frame
  double offset_m = 0.0;  ///< lateral offset from the global path, m (> 0 left)
};

/// One segment's free abscissae, each a share of its span: x = x_from + share (x_to - x_from).
/// P1 and P2 lie at the first knot's offset, P3 and P4 at the second's (the paper's x1..x4 of Q1).
struct SegmentShape {
  double p1 = 0.25;  ///< share of P1, in (0, 1); default 0.25
  double p2 = 0.5;   ///< share of P2, > p1 (Fit4's order), < 1; default 0.5
  double p3 = 0.5;   ///< share of P3, in (0, 1); default 0.5
  double p4 = 0.75;  ///< share of P4, > p3, < 1; default 0.75
};

/// How the vehicle enters the chain at its first knot (docs/model.md §12): its heading from the
/// global path and its curvature, with the road's curvature and its rate there where the chain
/// lies in a road's Frenet frame (§13; 0 on a straight global path). The offset is the first
/// knot's. Default: parallel to the global path, turning as it does, the paper's start.
struct ChainStart {
  double heading_rad = 0.0;          ///< relative to the global path, rad, in (-pi/2, pi/2); default 0
  /// Signed curvature in the plane, 1/m (> 0 turning left), less that of the road's parallel at
  /// the first knot's offset d, k_r / (1 - k_r d) (0 on a straight road); default 0.
  double curvature = 0.0;
  double road_curvature = 0.0;       ///< the road's curvature at the first knot, 1/m; default 0
  double road_curvature_rate = 0.0;  ///< its rate along the road there, 1/m^2; default 0
  bool along_the_road() const { return heading_rad == 0.0 && curvature == 0.0; }
};

/// The chain: knots in increasing x, one shape per segment between consecutive knots.
class KnotChain {
 public:
  /// At least two knots, abscissae strictly increasing and finite; shapes.size() ==
  /// knots.size() - 1; the start's heading within (-pi/2, pi/2). Throws Error naming the field
  /// otherwise.
  KnotChain(std::vector<Knot> knots, std::vector<SegmentShape> shapes, ChainStart start = {});

  const std::vector<Knot>& knots() const { return knots_; }
  const std::vector<SegmentShape>& shapes() const { return shapes_; }
  const ChainStart& start() const { return start_; }
  /// The segments' curves, in order; segment i runs from knot i to knot i + 1.
  const std::vector<BezierCurve>& segments() const { return segments_; }

  double length() const;  ///< m
  /// The extremes over the whole chain; u in [0, n] for n segments (segment i at u - i).
  CurveExtremum max_abs_curvature() const;                       ///< 1/m
  CurveExtremum max_abs_heading() const;                         ///< rad, relative to +X
  CurveExtremum max_abs_steer_change(double wheelbase_m) const;  ///< rad/m (BezierCurve::steer_change)
  CurveExtremum min_distance_to(Vec2 p) const;                   ///< m
  /// The largest |offset| of any control point, m, which bounds every point's (the convex hull):
  /// the largest |knot offset|, or the first segment's P1 and P2 where the start turns.
  double max_abs_offset() const;
  /// Samples at fixed arc-length spacing (m, > 0), the first and last knots included.
  std::vector<PathSample> sample(double spacing) const;
  /// The chain as a curve in the Frenet frame of `road` (x = s, y = d; docs/model.md §13), sampled
  /// in the plane every `spacing` m (> 0) of its own arc length, the ends included; each sample
  /// with its road station, its heading relative to the road.
  std::vector<PathSample> sample_on(const Road& road, double spacing) const;

 private:
  std::vector<Knot> knots_;
  std::vector<SegmentShape> shapes_;
  ChainStart start_;
  std::vector<BezierCurve> segments_;
};

/// The six control points of the segment from `from` to `to` with `shape`, m; with `start` (the
/// chain's first segment), P1 and P2 take on its heading and curvature (docs/model.md §12).
std::vector<Vec2> segment_control_points(const Knot& from, const Knot& to, const SegmentShape& shape,
                                         const ChainStart* start = nullptr);

}  // namespace riskpath
