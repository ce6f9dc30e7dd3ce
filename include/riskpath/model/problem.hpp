#pragma once
// One risk-avoidance planning problem in the path frame (origin at the start of the avoidance, +X
// along the global path), its anchor and curves, and the box of genes an optimiser searches
// (paper §5.2.2, docs/model.md §5).

#include <optional>
#include <vector>

#include "riskpath/geometry/avoidance_path.hpp"
#include "riskpath/geometry/road.hpp"
#include "riskpath/model/risk_field.hpp"
#include "riskpath/model/vehicle.hpp"
#include "riskpath/optimize/optimizer.hpp"

namespace riskpath {

/// How far the path may leave the global path on each side (bounds h).
struct Corridor {
  double left_m = 0.0;   ///< max h on the left (+Y), m, >= 0
  double right_m = 0.0;  ///< max -h on the right (-Y), m, >= 0
};

/// One risk-avoidance problem in the path frame (origin at the start, +X along the global path).
struct PlanningProblem {
  /// The risks (paper §4: one), each centre in the path frame with x > 0; the paper's planner
  /// takes exactly one (single_risk).
  std::vector<RiskPoint> risks;
  Vehicle vehicle;                                ///< limits (paper §3)
  RiskDistance risk_distance = RiskDistance::edge;  ///< K convention; default edge
  /// Bounds on h. Default: |h| <= x_risk tan(max heading), which no feasible path can exceed.
  std::optional<Corridor> corridor;
  /// The vehicle's offset, heading and curvature at the start, relative to the global path
  /// (docs/model.md §2.5); default on it, the paper's case.
  StartState start_state;
  /// The global path where it bends (docs/model.md §13), in the path frame: s = 0 at the origin,
  /// heading +X there. Absent: the straight +X axis, the paper's. A road is planned by the knot
  /// chain (plan_chain), in its Frenet frame.
  std::optional<Road> road;
};

/// Whether the problem is the knot chain's (docs/model.md §12, §13): several risks, a road that
/// bends, or a risk with a keep-out radius of its own. Otherwise the paper's planner (plan) takes
/// it, its keep-out R_V.
inline bool needs_chain(const PlanningProblem& problem) {
  return problem.risks.size() > 1 || problem.road || (problem.risks.size() == 1 && problem.risks.front().radius_m);
}

/// How far along the global path `p` lies, m: its arc length s on the road, or its x on a straight one.
inline double along_m(const PlanningProblem& problem, Vec2 p) { return problem.road ? problem.road->project(p).x : p.x; }

/// Throws Error if the problem is malformed or no path can avoid the risk (the start inside the
/// vehicle circle, the risk behind or abreast the start, or, from the global path, the circle
/// blocking every heading within the heading limit); with a road, if a risk lies past its end.
void validate(const PlanningProblem& problem);

/// The keep-out radius of a risk: its own radius_m, else the vehicle's, m.
double keep_out_m(const RiskPoint& risk, const Vehicle& vehicle);

/// The problem's one risk, which the paper's two mirrored quintics avoid. Throws Error naming
/// `risks` where there is none or more than one.
const RiskPoint& single_risk(const PlanningProblem& problem);

/// Where the problem's avoidance paths start (x0 = 0, the path frame's origin) and mirror (x5, the
/// risk centre's abscissa), m.
inline PathAnchor anchor_of(const PlanningProblem& problem) {
  return {0.0, single_risk(problem).position.x, problem.start_state};
}

/// The problem's avoidance path of the free variables `params` (m, path frame).
inline AvoidancePath path_of(const PlanningProblem& problem, const AvoidanceParams& params) {
  return AvoidancePath(anchor_of(problem), params);
}

/// The box of genes (x1, x2, x3, x4, h) an optimiser searches: x1..x4 in [x0, x5], h within the
/// corridor (by default |h| <= (x5 - x0) tan(max heading)).
Bounds gene_bounds(const PlanningProblem& problem);

}  // namespace riskpath
