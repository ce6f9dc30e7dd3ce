#pragma once
// One point of a path sampled by arc length (AvoidancePath::sample, KnotChain::sample, sample_on).

#include <optional>

#include "riskpath/geometry/vec2.hpp"

namespace riskpath {

/// Where a sample of a path along a road that bends lies on the road (docs/model.md §13).
struct RoadStation {
  double s_m = 0.0;          ///< arc length along the road from the start, m
  double offset_m = 0.0;     ///< offset d from the road, m (> 0 left)
  double heading_rad = 0.0;  ///< the road's own direction there, rad CCW from the path frame's +X
};

/// One point of a sampled path.
struct PathSample {
  double s = 0.0;          ///< arc length from the path's start, m
  Vec2 position;           ///< m, path frame
  double heading = 0.0;    ///< rad, relative to the global path (+X, or the road's direction where it bends)
  double curvature = 0.0;  ///< signed, 1/m (> 0 turning left)
  std::optional<RoadStation> road;  ///< on a road that bends (KnotChain::sample_on); absent on a straight one
  /// The direction of travel, rad CCW from the path frame's +X.
  double yaw_rad() const { return road ? heading + road->heading_rad : heading; }
};

}  // namespace riskpath
