#pragma once
// A global path that bends (docs/model.md §13): a polyline smoothed into a curvature-continuous
// road, parametrised by arc length s, and the Frenet frame along it (s, offset d > 0 left).

#include <vector>

#include "riskpath/geometry/vec2.hpp"

namespace riskpath {

/// The road at arc length s: where it is, where it heads, how it turns.
struct RoadPoint {
  Vec2 position;             ///< m
  double heading_rad = 0.0;  ///< direction of travel, rad counter-clockwise from +X
  double curvature = 0.0;    ///< signed, 1/m (> 0 turning left)
  double curvature_rate = 0.0;  ///< d curvature / ds, 1/m^2
  Vec2 tangent() const;      ///< unit, along the road
  Vec2 normal() const;       ///< unit, 90 deg counter-clockwise of the tangent (offset d > 0)
};

/// A point given in the Frenet frame of a road, with its first three derivatives along a curve
/// parameter u (a Bezier segment's): s, s', s'', s''' and d, d', d'', d'''.
struct FrenetJet {
  double s[4] = {0.0, 0.0, 0.0, 0.0};  ///< arc length along the road and its u-derivatives, m
  double d[4] = {0.0, 0.0, 0.0, 0.0};  ///< offset from the road and its u-derivatives, m
};

/// What a curve given in the Frenet frame is at one u in the plane (Road::map).
struct CartesianJet {
  Vec2 position;               ///< m
  double speed = 0.0;          ///< |dP/du|, m per unit u
  double heading_rad = 0.0;    ///< direction of travel, rad counter-clockwise from +X
  double relative_heading_rad = 0.0;  ///< from the road's direction at s, rad, (-pi, pi]
  double half_tan = 0.0;       ///< tan(|relative heading| / 2), smooth and monotone in it
  double curvature = 0.0;      ///< signed, 1/m
  double curvature_rate = 0.0; ///< d curvature / d (arc length of the curve), 1/m^2
};

/// A road through the vertices of a polyline: a natural cubic spline in the chord length of the
/// vertices (C2, so that its curvature is continuous), then tabulated by arc length about every
/// 0.1 m (a whole number of steps end to end). Position and heading between table entries are
/// cubic Hermite in s, the curvature linear (its rate constant in each step). s = 0 where `origin`
/// projects onto it; the road runs on straight past both ends of the polyline.
class Road {
 public:
  /// At least two vertices, consecutive ones at least 1e-3 m apart, all finite; no turn of more
  /// than 150 deg at a vertex. `origin` is projected onto the road: s = 0 there. Throws Error
  /// naming `field` otherwise.
  Road(const std::vector<Vec2>& vertices, Vec2 origin, const char* field = "global_path");

  /// The first vertex's s, m (> 0 only where the origin projects before the first vertex).
  double begin_s() const { return begin_s_; }
  double end_s() const { return end_s_; }      ///< the last vertex's s, m
  RoadPoint at(double s) const;                ///< past the ends: straight on
  /// The road point nearest to `p`: its s and the signed offset d (> 0 left of the road), m.
  Vec2 project(Vec2 p) const;
  /// The same, looked for within `window_m` of arc length `s_near` first (the whole road where
  /// the nearest point lies at that window's edge): a point that moves along it, step by step.
  Vec2 project(Vec2 p, double s_near, double window_m) const;
  /// The road's point at (s, d), m.
  Vec2 to_cartesian(double s, double d) const;
  /// A curve in the Frenet frame at one u, in the plane (docs/model.md §13).
  CartesianJet map(const FrenetJet& jet) const;
  /// The road sampled from begin_s() to end_s(), both included, in equal steps of at most `spacing_m`.
  std::vector<Vec2> polyline(double spacing_m) const;
  /// The same road in the frame of its point at arc length `s_m` (origin there, +X along its
  /// heading), s measured from there: where a plan starts part way along it.
  Road rebased(double s_m) const;
  /// Largest |curvature| of the road, 1/m.
  double max_abs_curvature() const { return max_abs_curvature_; }

 private:
  struct Entry {
    Vec2 position;
    double heading_rad, curvature;
  };
  // The table entry nearest to p among [first, last]; the projection from the entry `nearest`.
  std::size_t nearest_entry(Vec2 p, std::size_t first, std::size_t last) const;
  Vec2 project_from(Vec2 p, std::size_t nearest) const;

  double table_step_m_ = 0.0;
  double begin_s_ = 0.0, end_s_ = 0.0;
  double max_abs_curvature_ = 0.0;
  std::vector<Entry> table_;  // every table_step_m_ from begin_s_
};

}  // namespace riskpath
