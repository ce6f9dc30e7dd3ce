#pragma once
// Samples along consecutive Bezier segments at one arc-length spacing (AvoidancePath, KnotChain).

#include <vector>

#include "riskpath/geometry/bezier.hpp"
#include "riskpath/geometry/path_sample.hpp"

namespace riskpath::detail {

/// Samples every `spacing` m (> 0) of arc length along `segments` in turn, the first segment's
/// start and the last one's end included; each segment's own arc lengths in `lengths`, m. The
/// spacing runs on across joins (a join is the previous segment's last sample). Throws Error
/// where more than a million samples would be needed.
std::vector<PathSample> sample_segments(const std::vector<const BezierCurve*>& segments,
                                        const std::vector<double>& lengths, double spacing);

}  // namespace riskpath::detail
