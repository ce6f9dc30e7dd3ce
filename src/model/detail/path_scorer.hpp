#pragma once
// The optimiser's fast view of one avoidance-path candidate (paper §5.2.2): feasibility, graded
// violation and risk from one quintic (Q2 mirrors Q1 about the line through the risk centre),
// from Bernstein basis values tabulated once at fixed nodes.
//
// Limits are checked at the Gauss-Legendre nodes of the risk integral plus geometric ladders
// (ratio 8, down to ~4e-11) at both ends, where a vanishing control leg makes the curvature spike
// in a sliver of u (docs/model.md §2.4); a sample near its limit (within 10-50%) is refined to the exact
// extremum by Halley or Newton steps on its derivative (bracketed root-finding where they do not
// settle). Where the P2 -> P3 leg runs backwards, the curvature is also sampled on a uniform grid
// and on a finer one around the slowest node, and whether x' turns negative anywhere is decided by
// subdivision; where x' dips inside below 5% of its largest value, the exact root-based search
// decides the curvature. The node samples are taken in branch-free loops that the compiler
// vectorises (on x86-64 an AVX2 version is chosen at run time; it gives the same bits).

#include "riskpath/geometry/avoidance_path.hpp"
#include "riskpath/optimize/optimizer.hpp"

namespace riskpath::detail {

struct ScorerSetup {
  double x_start = 0.0;          ///< x0, m
  double x_mirror = 0.0;         ///< x5 = x_risk, m
  double h_lower = 0.0;          ///< corridor on h, m
  double h_upper = 0.0;
  double max_curvature = 0.0;    ///< 1/m
  double max_heading_rad = 0.0;  ///< rad, in (0, pi/2)
  double radius_m = 0.0;         ///< R_V
  Vec2 risk;                     ///< risk centre, path frame; risk.x == x_mirror
  double decay = 0.0;            ///< alpha, 1/m
  double risk_scale = 0.0;       ///< peak, times exp(alpha R_V) for edge distance
  double wheelbase_m = 0.0;      ///< L, m (the steering-rate limit's delta = atan(L k))
  double max_steer_change = 0.0; ///< limit on |d delta / ds|, rad/m; 0 = none
  StartState start;              ///< the state at P0 (docs/model.md §2.5); default on the global path
};

class PathScorer {
 public:
  explicit PathScorer(const ScorerSetup& setup);
  Score score(const AvoidanceParams& params) const;

  /// Gauss-Legendre nodes of the risk integral over Q1.
  static constexpr std::size_t risk_nodes = 16;

 private:
  ScorerSetup s_;
  // The curve's derivatives are taken at unit scale, its x and h divided by scale_ (a power of two
  // near x5 - x0), so that their products stay normal numbers whatever the problem's size (a
  // 1e-303 m path underflowed, issue #7); positions and distances stay in metres. Exact powers of
  // two leave every result unchanged within normal ranges.
  double scale_ = 1.0;
  double unit_max_curvature_ = 0.0;  // max_curvature * scale_
  double per_half_tan_ = 0.0;        // 1 / tan(max_heading / 2), for the heading margins
  bool has_start_state_ = false;     // Q1 starts off the global path: Q1 and Q2 are scored apart
};

}  // namespace riskpath::detail
