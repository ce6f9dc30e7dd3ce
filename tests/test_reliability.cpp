// Reliability (issue #7, docs/reliability.md): regression tests for what fuzzing and the property
// sweep found, and the caps that bound every plan's work.

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "geometry/detail/quadrature.hpp"
#include "riskpath/geometry/avoidance_path.hpp"
#include "riskpath/error.hpp"
#include "riskpath/model/fitness.hpp"
#include "riskpath/optimize/iga.hpp"
#include "riskpath/plan/planner.hpp"
#include "riskpath/io/scenario.hpp"
#include "scenario_text.hpp"

namespace riskpath {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

using testing::edit;
const std::string& minimal = testing::minimal_scenario;

const auto expect_error = testing::expect_parse_error;

// fuzz_evaluate, timeout: a risk 1e251 m aside with R_V = 5e18 m made the field A exp(alpha R_V) = inf
// and the integrand inf * 0 = NaN, on which the adaptive quadrature bisected 2^30 times (a hang).
TEST(ReliabilityTest, FuzzTimeoutHugeRadiusIsRejected) {
  PlanningProblem p;
  p.risks = {{{59.64614259685959, -9.5272457962536129e+251}, 0.26812890753533691, 0.40151584458299799}};
  p.vehicle.wheelbase_m = 4.2570760723410341;
  p.vehicle.max_lateral_accel_mps2 = 6.9442199490482857;
  p.vehicle.speed_mps = 6.712950301214879;
  p.vehicle.radius_m = 5.0183274233760727e+18;
  p.vehicle.max_heading_rad = 1.3558823529411765;
  p.vehicle.max_steer_rad = 0.36743810916117381;
  const auto t0 = Clock::now();
  EXPECT_THROW(Fitness{p}, Error);
  EXPECT_LT(seconds_since(t0), 1.0);
}

// fuzz_evaluate: a risk 7.3e-304 m ahead makes the path that short; the products of its derivatives
// underflowed, so the exact search missed the heading extremum (evaluate called a 60 deg heading
// feasible under a 51 deg limit) and the scorer computed 0 * inf = NaN for the risk. Both now work
// at unit scale.
TEST(ReliabilityTest, TinyPathIsCheckedAtUnitScale) {
  PlanningProblem p;
  p.risks = {{{7.2911220195563967e-304, 20}, 10.0, 0.5}};
  p.vehicle.wheelbase_m = 1.1561246100097691;
  p.vehicle.radius_m = 0.2;
  p.vehicle.max_heading_rad = 0.88967863377495515;
  p.vehicle.max_curvature = 1.0;
  const AvoidanceParams a{1.3955663240557165e-304, 1.4010391334894431e-304, 4.097930596454219e-304,
                          5.9758607911768167e-304, 7.2911220195563967e-304};
  const Fitness fitness(p);
  const Evaluation e = fitness.evaluate(a);
  EXPECT_FALSE(e.feasible());
  // The same shape 1 m long: heading and curvature x length agree.
  const double to_metre = 1.0 / p.risks.front().position.x;
  const AvoidancePath unit({0.0, 1.0}, {a.x1 * to_metre, a.x2 * to_metre, a.x3 * to_metre, a.x4 * to_metre, a.h * to_metre});
  EXPECT_NEAR(e.metrics.max_heading_rad, unit.max_abs_heading().value, 1e-12);
  EXPECT_NEAR(e.metrics.max_curvature * p.risks.front().position.x, unit.max_abs_curvature().value,
              1e-9 * unit.max_abs_curvature().value);
  const Score score = fitness.score(Fitness::to_genes(a));
  EXPECT_GT(score.violation, 0.0);
  EXPECT_TRUE(std::isfinite(score.objective));
  EXPECT_NEAR(score.objective, e.metrics.risk, 1e-6 * e.metrics.risk);
}

// fuzz_evaluate: a straight path (h = 0) whose backwards P2 -> P3 leg makes x' < 0 between the
// scorer's nodes runs backwards there (heading 180 deg), yet the scorer called it feasible.
TEST(ReliabilityTest, ScorerSeesABackwardsDipBetweenItsNodes) {
  PlanningProblem p;
  p.risks = {{{10.0, 5.0}, 1.0, 0.1}};
  p.vehicle.radius_m = 0.8;
  p.vehicle.max_heading_rad = 0.338;
  const double share = 10.0 / 7.2911220195563967e-304;
  const AvoidanceParams a{7.9106711637600544e-305 * share, 5.9757758762724288e-304 * share, 0.0,
                          2.3656490363235897e-304 * share, 0.0};
  const Fitness fitness(p);
  const Evaluation e = fitness.evaluate(a);
  EXPECT_FALSE(e.feasible());
  EXPECT_DOUBLE_EQ(e.metrics.max_heading_rad, std::numbers::pi);
  EXPECT_GT(fitness.score(Fitness::to_genes(a)).violation, 0.0);
}

// fuzz_evaluate: a backwards P2 -> P3 leg (x3 < x2) with x' positive throughout but slowing to a
// near-cusp between the scorer's nodes: |heading| peaks there at 52.0 deg under a 44.3 deg limit,
// while the nodes saw 37 deg and the scorer called the curve feasible.
TEST(ReliabilityTest, ScorerSeesAHeadingPeakWhereABackwardsLegSlowsBetweenItsNodes) {
  PlanningProblem p;
  p.risks = {{{60.0, 20.0}, 10.0, 0.48287058823529411}};
  p.vehicle.wheelbase_m = 3.1529411764705881;
  p.vehicle.max_lateral_accel_mps2 = 6.5386757613253666e+286;
  p.vehicle.speed_mps = 9.9058823529411768;
  p.vehicle.radius_m = 2.5152941277402672;
  p.vehicle.max_heading_rad = 0.77352941176470591;
  p.vehicle.max_steer_rad = 1.4205882352941177;
  p.vehicle.curvature_model = CurvatureModel::paper;
  p.corridor = Corridor{18.274509803921568, 18.274509803921568};
  const AvoidanceParams a{54.628604341955743, 54.823529411764703, 28.941176470588236, 54.823529411764611, -1.8768310546875};
  const Fitness fitness(p);
  const Evaluation e = fitness.evaluate(a);
  EXPECT_FALSE(e.feasible());
  EXPECT_GT(e.metrics.max_heading_rad, p.vehicle.max_heading_rad * 1.1);
  const Score score = fitness.score(Fitness::to_genes(a));
  EXPECT_GT(score.violation, 0.0);
  EXPECT_GT(score.margins[2], 0.0);  // the heading's margin
}

TEST(ReliabilityTest, QuadratureStopsOnANonFiniteOrRoughIntegrand) {
  const auto t0 = Clock::now();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(std::isnan(detail::integrate([nan](double) { return nan; }, 0.0, 1.0)));
  EXPECT_TRUE(std::isnan(detail::integrate([nan](double u) { return u > 0.7 ? nan : 1.0; }, 0.0, 1.0)));
  EXPECT_TRUE(std::isinf(detail::integrate([](double u) { return u > 0.3 ? INFINITY : 1.0; }, 0.0, 1.0)));
  // Never within tolerance: a function of pseudo-random sign at every point.
  const double rough = detail::integrate(
      [](double u) { return std::sin(1e15 * u) > 0 ? 1.0 : -1.0; }, 0.0, 1.0, 1e-15);
  EXPECT_TRUE(std::isfinite(rough));
  EXPECT_LT(seconds_since(t0), 2.0);
  // Smooth integrands are unaffected.
  EXPECT_NEAR(detail::integrate([](double u) { return std::exp(u); }, 0.0, 1.0), std::exp(1.0) - 1.0, 1e-13);
}

TEST(ReliabilityTest, ProblemNumbersAreBounded) {
  expect_error(minimal + "corridor: {left_m: 1e300, right_m: 1}\n", "corridor.left_m");
  expect_error(edit(minimal, "position: [10, 0]", "position: [1e7, 0]"), "risks[0].position.x");
  expect_error(edit(minimal, "peak: 1.0", "peak: 1e200"), "risks[0].peak");
  expect_error(edit(minimal, "decay: 0.02", "decay: 200"), "decay x radius");
  expect_error(edit(minimal, "wheelbase_m: 3.0", "wheelbase_m: 1e7"), "vehicle.wheelbase_m");
  expect_error(edit(minimal, "radius_m: 2.7", "radius_m: 1e300"), "vehicle.radius_m");
  expect_error(edit(minimal, "speed_mps: 4.0", "speed_mps: 1e300"), "vehicle.speed_mps");
  expect_error(edit(minimal, "speed_mps: 4.0", "speed_mps: 5.4323092248661565e-312"), "vehicle.speed_mps");
  // fuzz_evaluate: a subnormal k_max (4.4e-319 1/m) that no curve with a subnormal offset could be checked against.
  expect_error(edit(minimal, "radius_m: 2.7", "radius_m: 2.7\n  max_curvature: 4.4441698909065968e-319"),
               "curvature limit");
  expect_error(edit(minimal, "radius_m: 2.7", "radius_m: 2.7\n  max_curvature: 1e-7"), "curvature limit");
  EXPECT_NO_THROW(parse_scenario(edit(minimal, "radius_m: 2.7", "radius_m: 2.7\n  max_curvature: 1e-6")));
}

TEST(ReliabilityTest, EvaluateOnHugeParametersReturnsQuickly) {
  PlanningProblem p;
  p.risks = {{{10, 0}, 1.0, 0.02}};
  const Fitness f(p);
  const auto t0 = Clock::now();
  for (const AvoidanceParams& a : {AvoidanceParams{1e300, -1e300, 1e300, -1e300, 1e300},
                                   AvoidanceParams{1e308, 1e308, 1e308, 1e308, 1e308},
                                   AvoidanceParams{1, 2, 3, 4, 1e-320}}) {
    try {
      const Evaluation e = f.evaluate(a);
      if (a.h > 1.0) EXPECT_FALSE(e.feasible());
      EXPECT_FALSE(std::isnan(e.violation));
    } catch (const Error&) {
    }
    const Score s = f.score(Fitness::to_genes(a));
    EXPECT_FALSE(std::isnan(s.violation));
  }
  EXPECT_LT(seconds_since(t0), 2.0);
}

TEST(ReliabilityTest, WaypointCountIsBounded) {
  const AvoidancePath path({0.0, 10.0}, {2, 4, 6, 8, 3});
  EXPECT_THROW(path.sample(1e-9), Error);
  EXPECT_NO_THROW(path.sample(0.1));
}

// The caps of validate(IgaParams) (docs/reliability.md): no settings run without end.
TEST(ReliabilityTest, LargestSettingsAreRejected) {
  IgaParams p;
  p.population = max_iga_population + 1;
  EXPECT_THROW(validate(p), Error);
  p.population = max_iga_population;
  p.generations = 1000000;
  EXPECT_THROW(validate(p), Error);
  p.time_budget_ms = 1000.0;  // a time budget does not lift the cap
  EXPECT_THROW(validate(p), Error);
  // The largest accepted generations at the largest population spend at most the cap.
  p.time_budget_ms = 0.0;
  p.generations = static_cast<int>((max_iga_evaluations - max_iga_population) / (max_iga_population / 2));
  EXPECT_NO_THROW(validate(p));
  EXPECT_LE(iga_evaluation_count(p), max_iga_evaluations);
  ++p.generations;
  EXPECT_THROW(validate(p), Error);

  expect_error(minimal + "optimizer: {algorithm: iga, population: 100000, generations: 1000000}\n",
               "optimizer.population");
  expect_error(minimal + "optimizer: {algorithm: iga, population: 5000, generations: 1000000}\n", "evaluations");
  expect_error(minimal + "optimizer: {local_evaluations: 1000001}\n",
               "optimizer.local_evaluations");
  expect_error(minimal + "optimizer: {algorithm: iga, population: 100, generations: 1000000}\n", "evaluations");
  expect_error(minimal + "optimizer: {time_budget_ms: 1e10}\n", "optimizer.time_budget_ms");
  expect_error(minimal + "optimizer: {time_budget_ms: -1}\n", "optimizer.time_budget_ms");
}

TEST(ReliabilityTest, LargeAllowedSettingsStopOnTheTimeBudget) {
  PlanningProblem problem;
  problem.risks = {{{10, 0}, 1.0, 0.02}};
  OptimizerSettings s;
  s.algorithm = Algorithm::iga;
  s.iga.population = max_iga_population;
  s.iga.generations = 3000;
  s.time_budget_ms = 50.0;
  const auto t0 = Clock::now();
  const PlanResult r = plan(problem, s);
  EXPECT_LT(seconds_since(t0), 5.0);  // one generation of 5000 overshoots the budget a little
  EXPECT_FALSE(r.converged);
}

}  // namespace
}  // namespace riskpath

namespace riskpath {
namespace {

// riskpath_sweep --seed 1 --start 50: a plan with h = 0 and x3 < x2 runs backwards along the
// global path (heading pi), yet max_abs_heading found no inflection on the straight line and
// reported 0, so evaluate called it feasible.
TEST(ReliabilityTest, SweepStraightPathRunningBackwardsBreaksTheHeadingLimit) {
  const Scenario sc = parse_scenario(R"yaml(
start: [-138.10474657496161, -401.3858890724224]
heading_deg: 194.79926768627843
risks: [{position: [-149.76114331337754, -416.11732519072552], peak: 0.033691251721896437, decay: 0.10468769537451322}]
risk_distance: center
corridor: {left_m: 7.8816593615938793, right_m: 0}
vehicle: {wheelbase_m: 2.6832149737054731, max_lateral_accel_g: 0.96992241662207157, speed_mps: 2.7203662907234625,
          radius_m: 0.37971327601174848, max_heading_deg: 29.784864632815271}
optimizer: {seed: 2649784039429439486}
)yaml");
  const AvoidanceParams params{4.437574090078032, 12.978057576347213, 1.7013485668422381, 6.773276546123642, 0.0};
  const Fitness fitness(sc.problem);
  const AvoidancePath path(fitness.anchor(), params);
  EXPECT_DOUBLE_EQ(path.max_abs_heading().value, std::numbers::pi);
  EXPECT_FALSE(fitness.evaluate(params).feasible());
  const PlanResult r = plan(sc.problem, sc.optimizer);
  if (r.status == PlanStatus::planned) EXPECT_LE(r.evaluation.metrics.max_heading_rad, sc.problem.vehicle.max_heading_rad);
}

}  // namespace
}  // namespace riskpath
