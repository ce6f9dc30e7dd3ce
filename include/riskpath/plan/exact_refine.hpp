#pragma once
// Refinement of a feasible curve against the exact report (Fitness::evaluate) rather than the
// optimiser's fast score: for best-known values and benchmark references.

#include <cstdint>

#include "riskpath/model/fitness.hpp"

namespace riskpath {

/// Refines a feasible curve by COBYLA (at most `max_evaluations` evaluations): the risk under
/// seven inequality constraints from Fitness::evaluate (the four gaps of Fit4's order, as shares
/// of x5 - x0, and the curvature, heading and clearance, as shares of their limits; an eighth,
/// the steering rate, where the vehicle has that limit). Returns the
/// lowest-risk curve it visits that passes Fitness::evaluate (the start, if none is better);
/// `evaluations` grows by the evaluations spent. Throws Error if the start is infeasible.
AvoidanceParams refine_exact(const Fitness& fitness, const AvoidanceParams& start, int max_evaluations,
                             std::int64_t& evaluations);

}  // namespace riskpath
