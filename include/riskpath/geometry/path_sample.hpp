#pragma once
// One point of a path sampled by arc length (AvoidancePath::sample, KnotChain::sample).

#include "riskpath/geometry/vec2.hpp"

namespace riskpath {

/// One point of a sampled path.
struct PathSample {
  double s = 0.0;          ///< arc length from the path's start, m
  Vec2 position;           ///< m, path frame
  double heading = 0.0;    ///< rad, relative to the global path (+X)
  double curvature = 0.0;  ///< signed, 1/m (> 0 turning left)
};

}  // namespace riskpath
