// Local refinement by NLopt's COBYLA (refine_locally), which searches an unbounded transform of the
// box: a run from a start on a bound ends within its evaluations.
#include <gtest/gtest.h>

#include <chrono>
#include <vector>

#include "riskpath/model/fitness.hpp"
#include "riskpath/optimize/local_refine.hpp"

namespace riskpath {
namespace {

TEST(LocalRefineTest, StartThatMadeCobylaSpinOnABoundEnds) {
  // Regression: the suite's infeasible-side-003 (a corridor that keeps the path on the risk's
  // side). From this start, on the corridor's bound, with the clearance broken and no move
  // reducing it, NLopt 2.7's COBYLA looped for ever in its trust-region step, past its evaluation
  // and time limits (NLopt issues 118 and 370), when the box was given to it as bound
  // constraints; the default planner hung on seed 50 of a large budget. With the box transformed
  // away the run ends, within its evaluations, and keeps the best point it saw (infeasible: the
  // problem has no feasible path). 20 000 random starts on this problem spun none.
  PlanningProblem p;
  p.risks = {{{36.556358, -2.28099}, 0.138626, 0.0454433}};
  p.corridor = Corridor{0.676873, 0.0};
  p.vehicle.wheelbase_m = 2.134417;
  p.vehicle.max_lateral_accel_mps2 = 0.73814 * standard_gravity_mps2;
  p.vehicle.speed_mps = 4.9589;
  p.vehicle.radius_m = 3.020889;
  p.vehicle.max_heading_rad = 39.064463 * 3.14159265358979323846 / 180.0;
  const Fitness f(p);
  const ScoreFunction score = [&f](const std::vector<double>& genes) { return f.score(genes); };
  LocalRefineParams params;
  params.max_evaluations = 666;
  params.initial_step = 0.36556358000000005;
  const std::vector<double> start = {0.7423745637282998, 1.1999878094988974, 3.2601264661022178, 24.368805013137973,
                                     0.67687299999999995};
  const auto begin = std::chrono::steady_clock::now();
  const OptimizerResult r = refine_locally(score, f.bounds(), start, params);
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - begin).count();
  EXPECT_GE(r.evaluations, 666);  // it ran to its evaluation limit: not cut off by the CPU limit inside a step
  EXPECT_LE(r.evaluations, 667);  // COBYLA's 666 and the start
  EXPECT_FALSE(r.best_score.feasible());
  for (std::size_t i = 0; i < r.best.size(); ++i) {
    EXPECT_GE(r.best[i], f.bounds().lower[i]) << i;
    EXPECT_LE(r.best[i], f.bounds().upper[i]) << i;
  }
  EXPECT_LT(ms, 5000.0);  // far above the few ms it takes, with room for a slow machine
}

}  // namespace
}  // namespace riskpath
