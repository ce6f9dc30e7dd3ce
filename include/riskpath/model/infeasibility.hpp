#pragma once
// A proof that a planning problem has no feasible path in the paper's family, from four facts
// every path of it obeys (docs/model.md §11): it passes through P5 = (x_risk, h) parallel to the
// global path, h lies within the gene bounds, no curve from heading 0 back to heading 0 within
// k_max and the heading limit gets farther aside at x_risk than two arcs joined by a straight, and
// none from a start heading turns parallel in less than sin|heading| / k_max.

#include <optional>
#include <string>

#include "riskpath/model/problem.hpp"

namespace riskpath {

/// Largest |h|, m, that any curve reaches at x = `x_risk_m` > 0 from heading 0 back to heading 0
/// with |k| <= `k_max_per_m` and |heading| <= `max_heading_rad` (< 90 deg): two arcs of radius
/// 1/k_max, joined by a straight at the heading limit where the arcs alone would pass it.
double reach_m(double x_risk_m, double k_max_per_m, double max_heading_rad);

/// The least distance, m, along the global path in which a curve from heading `heading_rad` (to
/// it) turns parallel to it with |k| <= `k_max_per_m` and every heading below 90 deg:
/// sin|heading| / k_max (an arc at k_max; dx >= cos(heading) d(heading) / k_max at each heading
/// it passes).
double turn_parallel_m(double heading_rad, double k_max_per_m);

/// For any path (the paper's family and the knot chain's): the argument that the start state
/// already breaks a limit every path must hold at its start ("proven: ..."): its heading from the
/// global path past the heading limit, or, on a straight global path, its curvature past k_max
/// (along a bend the road's own curvature adds to it, docs/model.md §12). None otherwise; claims a
/// proof only beyond 1e-9 (rad, 1/m).
std::optional<std::string> start_state_argument(const PlanningProblem& problem);

/// Where start_state_argument has none: the argument that the paper's family, Q1 parallel to the
/// global path at x_risk, cannot turn parallel in time from the start state's heading
/// (turn_parallel_m > x_risk); failing that, the argument, with its numbers, that no h is left for a feasible path ("proven: ..."), or none
/// where the three facts leave some h (the problem may still be infeasible). Claims a proof only
/// where every h misses by more than 1e-9 m. From a start state too: Q2 runs from heading 0 at P5
/// back to heading 0 on the global path over the same x_risk, so the reach bound holds for it.
std::optional<std::string> infeasibility_argument(const PlanningProblem& problem);

/// For any path within a corridor (the knot chain's, docs/model.md §12, §13): the argument that a
/// risk's keep-out circle covers the corridor's whole width where the path passes the risk's
/// station (its x, or its arc length along a road), so that every path enters it ("proven: ...");
/// none without a corridor or where no circle does. Claims a proof only beyond 1e-9 m.
std::optional<std::string> corridor_blocked_argument(const PlanningProblem& problem);

}  // namespace riskpath
