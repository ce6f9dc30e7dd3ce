#pragma once
// Graded constraint violation shared by the full report (fitness.cpp) and the fast scorer, so
// that both rank infeasible candidates alike.

#include <cmath>

namespace riskpath::detail {

/// Added to the graded violation of a limit broken only at its boundary (e.g. x1 == x0), so that
/// the violation is > 0 exactly when a limit is broken.
constexpr double boundary_violation = 1e-12;
/// A cusp (infinite curvature) counts as this much relative excess.
constexpr double max_relative_excess = 1e6;

/// Relative excess of value over bound (> 0), 0 within it; NaN and infinity count as the maximum.
inline double excess(double value, double bound) {
  if (value <= bound) return 0.0;  // the common case first (bound > 0)
  if (!(value <= bound * (1.0 + max_relative_excess))) return max_relative_excess;
  return value / bound - 1.0 + boundary_violation;
}

/// The shortest control leg Fit4 accepts, as a share of x5 - x0: a shorter end leg makes the
/// curvature spike at u within ~1e-10 of an end, below what double-precision u resolves (fuzzing
/// found a 1e-152 m leg whose spike the exact search could not see).
constexpr double min_gap_share = 1e-9;

/// Fit4 (x0 < x1 < x2 and x3 < x4 < x5) as a graded violation: the gaps that are not above
/// min_gap_share (x5 - x0), relative to x5 - x0.
inline double ordering_violation(const double (&gaps)[4], double scale) {
  const double least = min_gap_share * scale;
  if (gaps[0] > least && gaps[1] > least && gaps[2] > least && gaps[3] > least) return 0.0;  // the common case
  double v = 0.0;
  for (double g : gaps)
    if (!(g > least)) v += (std::isnan(g) ? 1.0 : min_gap_share - g / scale) + boundary_violation;
  return v;
}

/// How far Fit4's inner gaps (x2 - x1, x4 - x3) may close or cross, as a share of x5 - x0, and the
/// fast scorer still scores the candidate as its curve, with the order as its graded violation.
/// Optimal paths often lie on x1 = x2 or x3 = x4: COBYLA slides along that edge only where the
/// order is a constraint it can follow, and stalled up to 2% short of the optimum where crossing it
/// fell off a cliff. The end gaps stay strict (a closed end leg is a cusp).
constexpr double inner_gap_tolerance_share = 1e-3;

/// Whether a candidate out of order is within inner_gap_tolerance_share (end gaps in order).
inline bool nearly_ordered(const double (&gaps)[4], double scale) {
  const double least = min_gap_share * scale, tolerance = -inner_gap_tolerance_share * scale;
  return gaps[0] > least && gaps[3] > least && gaps[1] > tolerance && gaps[2] > tolerance;
}

/// Clearance (every point farther than R_V from the risk centre) as a graded violation.
inline double clearance_violation(double min_distance, double radius) {
  if (min_distance > radius) return 0.0;
  return (std::isnan(min_distance) ? 1.0 : 1.0 - min_distance / radius) + boundary_violation;
}

}  // namespace riskpath::detail
