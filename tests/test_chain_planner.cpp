// The planner past several risks (docs/model.md §12): planned chains re-checked densely against
// every limit and every risk's keep-out circle, and the sides it passes on.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <random>
#include <tuple>
#include <vector>

#include "riskpath/io/scenario.hpp"
#include "riskpath/model/infeasibility.hpp"
#include "riskpath/plan/chain_planner.hpp"

namespace riskpath {
namespace {

PlanningProblem two_risks_on_opposite_sides() {
  PlanningProblem p;
  p.vehicle.max_lateral_accel_mps2 = 4.0;  // 0.4 g with g = 10, the paper's k_max 0.31
  p.vehicle.curvature_model = CurvatureModel::paper;
  p.risks = {{{10, 1.0}, 1.0, 0.05}, {{25, -1.0}, 1.0, 0.05}};
  return p;
}

// Dense, independent re-check: 20001 samples per segment.
void expect_within_limits(const ChainPlanResult& r, const PlanningProblem& problem) {
  const KnotChain chain = ChainFitness(problem).chain(r.params);
  const double k_max = max_curvature(problem.vehicle);
  for (const BezierCurve& q : chain.segments()) {
    for (int i = 0; i <= 20000; ++i) {
      const double u = i / 20000.0;
      ASSERT_LE(std::abs(q.curvature(u)), k_max * (1 + 1e-12)) << "u " << u;
      ASSERT_LE(std::abs(q.heading(u)), problem.vehicle.max_heading_rad * (1 + 1e-12)) << "u " << u;
      for (const RiskPoint& risk : problem.risks)
        ASSERT_GT(distance(q.point(u), risk.position), keep_out_m(risk, problem.vehicle)) << "u " << u;
    }
  }
  EXPECT_DOUBLE_EQ(chain.segments().back().point(1.0).y, 0.0);  // back on the global path
}

/// Plans seeds 1..`seeds`, each planned and re-checked densely; the results.
std::vector<ChainPlanResult> plans_of_every_seed(const PlanningProblem& problem, std::uint64_t seeds) {
  std::vector<ChainPlanResult> plans;
  for (std::uint64_t seed = 1; seed <= seeds; ++seed) {
    OptimizerSettings s;
    s.iga.seed = seed;
    const ChainPlanResult r = plan_chain(problem, s);
    EXPECT_EQ(r.status, PlanStatus::planned) << "seed " << seed << ": " << (r.reasons.empty() ? "" : r.reasons[0]);
    if (r.status == PlanStatus::planned) expect_within_limits(r, problem);
    plans.push_back(r);
  }
  return plans;
}

/// plans_of_every_seed's risks.
std::vector<double> plan_every_seed(const PlanningProblem& problem, std::uint64_t seeds) {
  std::vector<double> risks;
  for (const ChainPlanResult& r : plans_of_every_seed(problem, seeds)) risks.push_back(r.evaluation.metrics.risk);
  return risks;
}

TEST(ChainPlannerTest, TwoRisksOnOppositeSidesPlanOnEverySeed) {
  const PlanningProblem problem = two_risks_on_opposite_sides();
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    OptimizerSettings s;
    s.iga.seed = seed;
    const ChainPlanResult r = plan_chain(problem, s);
    ASSERT_EQ(r.status, PlanStatus::planned) << "seed " << seed << ": " << (r.reasons.empty() ? "" : r.reasons[0]);
    EXPECT_TRUE(r.reasons.empty());
    expect_within_limits(r, problem);
  }
}

TEST(ChainPlannerTest, TwoRisksOnOppositeSidesFindTheBetterOfTwoMirroredBasins) {
  // Regression (chain suite pair-opposite-007): passing both risks on the right (risk 51.75, the
  // best known) and both on the left (58.32) are basins of much the same depth; the halving kept
  // the left one on seeds 1, 2 and 4. The side moves (the first stage's answer mirrored, and each
  // knot moved alone) reach the right one.
  PlanningProblem p;
  p.vehicle.wheelbase_m = 3.32, p.vehicle.max_lateral_accel_mps2 = 0.55 * standard_gravity_mps2;
  p.vehicle.speed_mps = 6.74, p.vehicle.radius_m = 2.96, p.vehicle.max_heading_rad = std::numbers::pi / 3;
  p.risks = {{{13.819, 1.018}, 2.537, 0.144}, {{32.461, -1.733}, 3.825, 0.162}};
  for (const double risk : plan_every_seed(p, 4)) EXPECT_LT(risk, 1.06 * 51.75);
}

TEST(ChainPlannerTest, AFieldOfFiveRisksIsPassedWideOfTheirSlowFields) {
  // Regression (chain suite field5-001): two of the five fields decay slowly (0.042 and 0.034
  // 1/m), and the least risk (337.07, the best known) passes wide of them all; the first stage
  // settled 13.07% above it on every seed, its starts all near the keep-out circles. The detours
  // (every knot at one offset, a multistart of their own) reach the wide basin.
  PlanningProblem p;
  p.vehicle.wheelbase_m = 3.05, p.vehicle.max_lateral_accel_mps2 = 0.26 * standard_gravity_mps2;
  p.vehicle.speed_mps = 3.38, p.vehicle.radius_m = 1.08, p.vehicle.max_heading_rad = std::numbers::pi / 4;
  p.risks = {{{10.16, 4.28}, 3.683, 0.181},   {{16.385, -1.578}, 3.714, 0.042},
             {{39.676, -0.695}, 2.993, 0.258}, {{48.308, 5.662}, 4.747, 0.034, 3.87},
             {{57.149, 0.437}, 3.278, 0.2}};
  for (const double risk : plan_every_seed(p, 2)) EXPECT_LT(risk, 1.01 * 337.07);
}

TEST(ChainPlannerTest, AFieldOfFiveRisksIsPassedAsFarOutAsTheHeadingLimitLetsTheDetoursReach) {
  // Regression (chain suite field5-005): the least risk (167.44, the best known before this
  // planner's detours; 166.10 since) passes four of
  // the five risks 8 to 9 m to the right, with a 36 m exit. The detours put every knot at one
  // offset with the exit of the segment before: past 5 m the first knot, 13.7 m along the road
  // with a 30 deg heading limit, and the short exit broke the heading limit, and the plan settled
  // 35.6% above it on every seed. Now each knot reaches at most 0.5 x tan(heading) and the exit is
  // at least 2 h / tan(heading) long.
  PlanningProblem p;
  p.vehicle.wheelbase_m = 2.59, p.vehicle.max_lateral_accel_mps2 = 0.36 * standard_gravity_mps2;
  p.vehicle.speed_mps = 7.19, p.vehicle.radius_m = 1.65, p.vehicle.max_heading_rad = std::numbers::pi / 6;
  p.risks = {{{13.728, 2.538}, 4.098, 0.074}, {{30.866, 2.229}, 3.787, 0.254}, {{30.981, -1.039}, 2.644, 0.16},
             {{36.074, -4.298}, 3.834, 0.219}, {{45.525, -1.279}, 3.059, 0.222}};
  for (const double risk : plan_every_seed(p, 2)) EXPECT_LT(risk, 1.01 * 167.44);
}

/// A scenario of the chain suite (bench/chain-suite) and its plan with `seed`.
std::pair<Scenario, ChainPlanResult> plan_suite_scenario(const std::string& name, std::uint64_t seed) {
  Scenario s = load_scenario(std::string(RISKPATH_SOURCE_DIR) + "/bench/chain-suite/" + name);
  OptimizerSettings settings = s.optimizer;
  settings.iga.seed = seed;
  ChainPlanResult r = plan_chain(s.problem, settings);
  return {std::move(s), std::move(r)};
}

TEST(ChainPlannerTest, OnABendTheBackOffTightensEachKeepOutByItsDistanceInThePlane) {
  // Regression (chain suite bend-geodetic-003, seed 9): the sampled score passed a chain 6.9 mm
  // inside the first risk's keep-out circle. The back-off tightened that circle by the chain's
  // distance to the risk taken in the road's (s, d) frame against the risk's plane position, to
  // 5.32 m instead of 2.80 m; no polish could meet it and the plan said "no feasible path". It now
  // takes the exact report's distance, in the plane.
  const auto [s, r] = plan_suite_scenario("bend-geodetic-003.yaml", 9);
  ASSERT_EQ(r.status, PlanStatus::planned) << (r.reasons.empty() ? "" : r.reasons[0]);
  const PlanningProblem& p = s.problem;
  for (const PathSample& w : ChainFitness(p).chain(r.params).sample_on(*p.road, 0.01))
    for (const RiskPoint& risk : p.risks) EXPECT_GT(distance(w.position, risk.position), keep_out_m(risk, p.vehicle));
}

TEST(ChainPlannerTest, RisksClearOfTheGlobalPathLetTheAvoidanceEndAtTheLastOfThem) {
  // Regression (chain suite pair-opposite-012): both keep-out circles lie clear of the global
  // path, and the least risk (38.71, the best known) stays on it and ends at the last risk's
  // abscissa. The structured starts all took the last segment's span as the exit, and 9 of 10
  // seeds ended 19-24% above it; the beam now also tries the shortest exit.
  for (std::uint64_t seed = 1; seed <= 2; ++seed) {
    const auto [s, r] = plan_suite_scenario("pair-opposite-012.yaml", seed);
    ASSERT_EQ(r.status, PlanStatus::planned) << "seed " << seed;
    expect_within_limits(r, s.problem);
    EXPECT_LT(r.evaluation.metrics.risk, 1.01 * 38.71) << "seed " << seed;
  }
}

TEST(ChainPlannerTest, ATenRiskFieldIsPassedAroundItsRisksAsFarAsTheLimitsLet) {
  // Regression (chain suite field10-002): the even detours (every knot at one offset, within the
  // heading limit) ran through the nearer risks' circles or past the curvature limit on short
  // segments, and every seed ended at 545.24 (the best-known file's 543.30 then came from the
  // same planner; 428.12 since). The detours around the risks (each segment rising as far as both
  // limits let it, each knot past its risks) find less than 0.8 of 543.30.
  const auto [s, r] = plan_suite_scenario("field10-002.yaml", 1);
  ASSERT_EQ(r.status, PlanStatus::planned);
  expect_within_limits(r, s.problem);
  EXPECT_LT(r.evaluation.metrics.risk, 0.8 * 543.30);
}

TEST(ChainPlannerTest, ACorridorOfNoWidthKeepsThePathOnTheGlobalPath) {
  // Regression: with no room aside every knot's offset is fixed at 0; the detours' line is then
  // one point over and over (its minima must still be one start, not none), and the structured
  // starts' unit genes were 0/0. Two risks clear of the road: the global path itself is the plan.
  PlanningProblem p = two_risks_on_opposite_sides();
  for (RiskPoint& r : p.risks) r.position.y = r.position.y > 0.0 ? 6.0 : -6.0;
  p.corridor = Corridor{0.0, 0.0};
  OptimizerSettings s;
  const ChainPlanResult r = plan_chain(p, s);
  ASSERT_EQ(r.status, PlanStatus::planned) << (r.reasons.empty() ? "" : r.reasons[0]);
  expect_within_limits(r, p);
  for (const double h : r.params.offsets_m) EXPECT_EQ(h, 0.0);
}

TEST(ChainPlannerTest, ASteeringRateLimitHoldsAlongTheChain) {
  // The front wheels turned no faster than the limit: v |d delta / ds| on every sample of every
  // segment, as the exact report (docs/model.md §3.4), and the report no less than the samples.
  // Without the limit the plan turns them at up to 294 rad/s (risk 44.57; with it, 49.48).
  PlanningProblem problem = two_risks_on_opposite_sides();
  problem.vehicle.max_steer_rate_rad_s = 1.0;
  OptimizerSettings s;
  const ChainPlanResult r = plan_chain(problem, s);
  ASSERT_EQ(r.status, PlanStatus::planned) << (r.reasons.empty() ? "" : r.reasons[0]);
  expect_within_limits(r, problem);
  const KnotChain chain = ChainFitness(problem).chain(r.params);
  double dense = 0.0;
  for (const BezierCurve& q : chain.segments())
    for (int i = 0; i <= 20000; ++i)
      dense = std::max(dense, problem.vehicle.speed_mps * std::abs(q.steer_change(i / 20000.0, problem.vehicle.wheelbase_m)));
  EXPECT_LE(dense, 1.0 * (1 + 1e-9));
  EXPECT_LE(dense, r.evaluation.metrics.max_steer_rate_rad_s * (1 + 1e-9) + 1e-12);
  EXPECT_GT(dense, 0.9);  // the limit binds
}

TEST(ChainPlannerTest, TwoRisksPlanFromAStartStateOffTheGlobalPath) {
  // The vehicle already 0.6 m left, heading 8 deg further left and turning left at k_max / 4 (a
  // replan mid-avoidance): the chain starts there with that heading and curvature, and rejoins.
  PlanningProblem problem = two_risks_on_opposite_sides();
  const double k_max = max_curvature(problem.vehicle);
  problem.start_state = {0.6, 8.0 * std::numbers::pi / 180.0, 0.25 * k_max};
  for (const ChainPlanResult& r : plans_of_every_seed(problem, 3)) {
    if (r.status != PlanStatus::planned) continue;  // (said above)
    const KnotChain chain = ChainFitness(problem).chain(r.params);
    const BezierCurve& first = chain.segments().front();
    EXPECT_NEAR(first.point(0).y, 0.6, 1e-9);
    EXPECT_NEAR(first.heading(0), problem.start_state.heading_rad, 1e-9);
    EXPECT_NEAR(first.curvature(0), 0.25 * k_max, 1e-9);
  }
}

TEST(ChainPlannerTest, AReplanFromTheAvoidanceCurveHasRoomToTurnBack) {
  // Regression (issue #15): the paper's scenario 1 within 90 deg/s of steering, replanned 5 m
  // along its own plan (bench/replan/paper-scenario-1-from-s5.yaml: 1.26 m left, heading 25.7 deg,
  // 5.23 m before the risk). The rest of that plan returns over 10 m; with the exit held to the
  // last knot's 5.23 m, no chain turned back within the limits ("no feasible path": the loop
  // would have braked on a path it could follow). From off the global path the exit may run
  // 4 / k_max, and 2 h / tan(max heading) for the widest offset h the knots can reach.
  PlanningProblem problem;
  problem.risks = {{{5.226372846, 0.0}, 1.0, 0.02}};
  problem.vehicle.max_lateral_accel_mps2 = 4.0;  // 0.4 g with g = 10, the paper's k_max 0.31
  problem.vehicle.curvature_model = CurvatureModel::paper;
  problem.vehicle.max_steer_rate_rad_s = 90.0 * std::numbers::pi / 180.0;
  problem.start_state = {1.255736398, 25.710865309 * std::numbers::pi / 180.0, 0.004810672};
  const ChainFitness fitness(problem);
  const Bounds& genes = fitness.bounds();
  const double widest_m = std::max(genes.upper.front(), -genes.lower.front());  // (one knot)
  const double tan_heading = std::tan(problem.vehicle.max_heading_rad);
  EXPECT_DOUBLE_EQ(genes.upper.back(), std::max(4.0 / fitness.max_curvature(), 2.0 * widest_m / tan_heading));
  for (const ChainPlanResult& r : plans_of_every_seed(problem, 3)) {
    if (r.status != PlanStatus::planned) continue;  // (said above)
    EXPECT_LE(r.evaluation.metrics.max_steer_rate_rad_s, *problem.vehicle.max_steer_rate_rad_s * (1 + 1e-9));
    EXPECT_GT(r.params.exit_length_m, fitness.knot_x_m().back());  // a return longer than the approach left
  }
  problem.start_state = {};  // on the global path the exit keeps to the last knot's distance
  EXPECT_DOUBLE_EQ(ChainFitness(problem).bounds().upper.back(), ChainFitness(problem).knot_x_m().back());
}

TEST(ChainPlannerTest, AReplanInACorridorHasRoomToTurnBackFromTheCorridorsSideOnly) {
  // The widest offset a knot can reach is the start's offset plus x tan(max heading), or the
  // corridor's side where nearer: a wide corridor does not stretch the exit's range; where that
  // offset is small, 4 / k_max bounds it.
  // (The default vehicle: tan(max heading) 1, 4 / k_max 16.3 m; the knot 10 m ahead reaches 11 m.)
  PlanningProblem problem;
  problem.risks = {{{10.0, 0.0}, 1.0, 0.02}};
  problem.start_state = {1.0, 0.2, 0.0};
  problem.corridor = Corridor{20.0, 20.0};
  const ChainFitness wide(problem);
  ASSERT_EQ(wide.knot_x_m().size(), 1u);
  const double tan_heading = std::tan(problem.vehicle.max_heading_rad);
  const double reach_m = 1.0 + wide.knot_x_m().back() * tan_heading;
  ASSERT_GT(2.0 * 9.0 / tan_heading, 4.0 / wide.max_curvature());  // (both below: the reach's term binds)
  EXPECT_DOUBLE_EQ(wide.bounds().upper.back(), 2.0 * reach_m / tan_heading);  // 22 m, not 2 x 20 m
  problem.corridor = Corridor{9.0, 9.0};
  EXPECT_DOUBLE_EQ(ChainFitness(problem).bounds().upper.back(), 2.0 * 9.0 / tan_heading);  // 18 m, not 22 m
  problem.corridor = Corridor{1.5, 1.5};  // a return from 1.5 m: four least turning radii bind
  EXPECT_DOUBLE_EQ(ChainFitness(problem).bounds().upper.back(), 4.0 / wide.max_curvature());
}

TEST(ChainPlannerTest, ThePapersAttemptBeforeTheChainHasNoEscalation) {
  // Where the chain plans instead, it escalates itself before it says no; on the global path, or
  // with the paper's GA, the settings stay as given.
  PlanningProblem problem;
  problem.risks = {{{10.0, 0.0}, 1.0, 0.02}};
  OptimizerSettings s;
  EXPECT_TRUE(settings_before_chain(problem, s).fast.escalate);
  problem.start_state = {0.5, 0.1, 0.0};
  ASSERT_TRUE(chain_plans_instead(problem, s));
  const OptimizerSettings before = settings_before_chain(problem, s);
  EXPECT_FALSE(before.fast.escalate);
  EXPECT_EQ(before.fast.escalation_evaluations, s.fast.escalation_evaluations);  // (the repair's gate)
  EXPECT_EQ(before.fast.samples, s.fast.samples);
  s.algorithm = Algorithm::iga;
  EXPECT_TRUE(settings_before_chain(problem, s).fast.escalate);
}

TEST(ChainPlannerTest, AStartPastTheHeadingLimitIsProvenInfeasible) {
  // Heading 50 deg against the limit of 45: every path breaks it at its start; the verdict says so.
  PlanningProblem problem = two_risks_on_opposite_sides();
  problem.start_state.heading_rad = 50.0 * std::numbers::pi / 180.0;
  const ChainPlanResult r = plan_chain(problem, OptimizerSettings{});
  EXPECT_EQ(r.status, PlanStatus::infeasible);
  EXPECT_NE(r.argument.find("past the heading limit 45 deg"), std::string::npos) << r.argument;
}

TEST(ChainPlannerTest, TheChainPlansInsteadOnlyFromOffThePathWithTheDefaultPlannerAndNoProof) {
  // The rule `riskpath plan` and `simulate` share for a one-risk problem the paper's planner
  // found no path for.
  PlanningProblem problem;
  problem.risks = {{{10, 0.0}, 1.0, 0.05}};
  const OptimizerSettings fast;
  EXPECT_FALSE(chain_plans_instead(problem, fast));  // on the global path: the paper's case
  problem.start_state = {0.5, 20.0 * std::numbers::pi / 180.0, 0.0};
  EXPECT_TRUE(chain_plans_instead(problem, fast));
  OptimizerSettings iga;
  iga.algorithm = Algorithm::iga;
  EXPECT_FALSE(chain_plans_instead(problem, iga));  // the paper's GA, asked for, stays the paper's
  problem.start_state.heading_rad = 50.0 * std::numbers::pi / 180.0;  // past the limit of 45: proven
  ASSERT_TRUE(start_state_argument(problem).has_value());
  EXPECT_FALSE(chain_plans_instead(problem, fast));
}

TEST(ChainPlannerTest, AStartHeadingOutOfTheCorridorStaysWithinIt) {
  // Regression: the corridor bounded the knots' offsets only, which bounds the whole chain while
  // every control point lies at one. From 3 m left, heading 20 deg further left, with the
  // corridor's edge at 4.5 m, the first segment's P1 and P2 on that heading took the path to
  // 4.65 m, unchecked.
  PlanningProblem problem = two_risks_on_opposite_sides();
  problem.corridor = Corridor{4.5, 6.0};
  problem.start_state = {3.0, 20.0 * std::numbers::pi / 180.0, 0.0};
  const ChainPlanResult r = plan_chain(problem, OptimizerSettings{});
  ASSERT_EQ(r.status, PlanStatus::planned) << (r.reasons.empty() ? "" : r.reasons[0]);
  expect_within_limits(r, problem);
  double left = -INFINITY, right = INFINITY;
  for (const PathSample& w : ChainFitness(problem).chain(r.params).sample(0.01))
    left = std::max(left, w.position.y), right = std::min(right, w.position.y);
  EXPECT_LE(left, 4.5 + 1e-12);
  EXPECT_GE(right, -6.0 - 1e-12);
  // A chain whose P1 leaves the corridor is reported so.
  ChainParams out = r.params;
  out.shapes.front().p1 = 0.6, out.shapes.front().p2 = 0.8;
  const Evaluation e = ChainFitness(problem).evaluate(out);
  EXPECT_TRUE(std::any_of(e.violations.begin(), e.violations.end(), [](const Violation& v) { return v.limit == "corridor"; }));
}

TEST(ChainPlannerTest, AStartHeadingThatCannotTurnBackByTheRiskMovesTheFirstKnot) {
  // Regression (the suite's start-state-021, with the risk's own radius: the chain's): 11 m/s,
  // k_max 0.0304 1/m, heading 38 deg left, a risk 7.1 m ahead on the right. Parallel to the road
  // again takes at least sin 38 / k_max = 20.2 m: the knot at the risk's abscissa left no path.
  PlanningProblem p;
  p.vehicle.wheelbase_m = 3.088687, p.vehicle.max_lateral_accel_mps2 = 0.373494 * standard_gravity_mps2;
  p.vehicle.speed_mps = 10.974173, p.vehicle.radius_m = 2.07735, p.vehicle.max_heading_rad = 51.98428 * std::numbers::pi / 180;
  p.risks = {{{7.126965, -5.427302}, 5.429439, 0.091544, 2.07735}};
  p.start_state = {0.0, 38.200669 * std::numbers::pi / 180, 0.0198144};
  const ChainFitness fitness(p);
  EXPECT_GE(fitness.knot_x_m().front(), 3.0 * std::sin(p.start_state.heading_rad) / max_curvature(p.vehicle));
  const ChainPlanResult r = plan_chain(p, OptimizerSettings{});
  ASSERT_EQ(r.status, PlanStatus::planned) << (r.reasons.empty() ? "" : r.reasons[0]);
  expect_within_limits(r, p);
}

TEST(ChainPlannerTest, ARiskOnABendPlansFromAStartStateOffTheRoad) {
  // On a road turning right on a 60 m circle, 0.4 m left of it, heading 5 deg from it to the
  // right and turning 0.02 1/m more to the right than its parallel: the plan starts in that state
  // and keeps every limit on dense samples in the plane.
  PlanningProblem p;
  p.vehicle.max_lateral_accel_mps2 = 4.0;
  std::vector<Vec2> v;
  for (int i = -5; i <= 90; ++i) v.push_back({60.0 * std::sin(i / 60.0), -60.0 * (1 - std::cos(i / 60.0))});
  p.road.emplace(v, Vec2{0, 0});
  p.risks = {{p.road->to_cartesian(18.0, 0.5), 1.0, 0.05}};
  p.start_state = {0.4, -5.0 * std::numbers::pi / 180.0, -0.02};
  const ChainPlanResult r = plan_chain(p, OptimizerSettings{});
  ASSERT_EQ(r.status, PlanStatus::planned) << (r.reasons.empty() ? "" : r.reasons[0]);
  const std::vector<PathSample> w = ChainFitness(p).chain(r.params).sample_on(*p.road, 0.02);
  const RoadPoint at = p.road->at(0.0);
  EXPECT_NEAR(w.front().road->offset_m, 0.4, 1e-12);
  EXPECT_NEAR(w.front().heading, p.start_state.heading_rad, 1e-9);
  EXPECT_NEAR(w.front().curvature, -0.02 + at.curvature / (1 - 0.4 * at.curvature), 1e-9);
  for (std::size_t i = 1; i + 1 < w.size(); ++i) {
    EXPECT_GT(distance(w[i].position, p.risks[0].position), p.vehicle.radius_m);
    EXPECT_LE(std::abs(w[i].heading), p.vehicle.max_heading_rad + 1e-9);
    const Vec2 a = w[i - 1].position, b = w[i].position, c = w[i + 1].position;
    EXPECT_LE(2.0 * std::abs(cross(b - a, c - a)) / (distance(a, b) * distance(b, c) * distance(a, c)),
              max_curvature(p.vehicle) * 1.01);
  }
  EXPECT_NEAR(w.back().road->offset_m, 0.0, 1e-9);
}

TEST(ChainPlannerTest, FiveRisksOnAlternatingSidesPlanOnEverySeed) {
  // Regression: the sampled score refined only its highest grid sample of |k|, and a neighbouring
  // lobe's peak up to 1.7% higher passed; the exact report then rejected 1 to 3 of these 5 seeds.
  PlanningProblem problem = two_risks_on_opposite_sides();
  problem.risks.clear();
  for (int i = 0; i < 5; ++i) problem.risks.push_back({{10.0 + 8 * i, i % 2 ? -1.5 : 1.5}, 1.0 + 0.3 * i, 0.05});
  plan_every_seed(problem, 5);
}

// Regression: with random starts only, the seeds of the example minefield (six risks of two
// classes) ended 9 of 10 planned, their risks 17% apart (266.3 to 311.7): in 21 genes the samples
// seldom hit the pattern of sides that is best. The patterned starts hold every seed within 0.1%.
TEST(ChainPlannerTest, TheMinefieldPlansOnEverySeedWithinATenthOfAPercent) {
  PlanningProblem problem = two_risks_on_opposite_sides();
  problem.vehicle = Vehicle{};  // the README's vehicle, as examples/minefield.yaml
  const RiskPoint mine{{0, 0}, 1.0, 0.1}, shell{{0, 0}, 3.0, 0.04, 4.0};
  problem.risks.clear();
  for (auto [x, y, kind] : {std::tuple{10.0, 4.0, mine}, {16.0, -3.5, mine}, {24.0, 6.0, shell}, {31.0, -4.0, mine},
                            {38.0, 0.0, shell}, {46.0, 3.5, mine}}) {
    kind.position = {x, y};
    problem.risks.push_back(kind);
  }
  const std::vector<double> risks = plan_every_seed(problem, 3);
  const auto [least, most] = std::minmax_element(risks.begin(), risks.end());
  EXPECT_LE(*most, *least * 1.001);
}

// Regression (hostile run): the chain planner ignored the time budget (the minefield took 250 ms
// with a budget of 50 ms, 100 risks 58 s with 2 s). Each stage now gets what is left, and a plan
// cut short says so.
TEST(ChainPlannerTest, ATimeBudgetCutsThePlanShortAndSaysSo) {
  PlanningProblem problem = two_risks_on_opposite_sides();
  for (int i = 2; i < 8; ++i) problem.risks.push_back({{10.0 + 8 * i, i % 2 ? -1.5 : 1.5}, 1.0, 0.05});
  OptimizerSettings s;
  const ChainPlanResult full = plan_chain(problem, s);
  s.time_budget_ms = 1.0;
  const ChainPlanResult cut = plan_chain(problem, s);
  EXPECT_TRUE(full.optimizer.converged);
  EXPECT_FALSE(cut.optimizer.converged);
  EXPECT_LT(cut.optimizer.evaluations, full.optimizer.evaluations / 2);
}

/// A road from 5 m behind the origin, straight on, 120 m along an arc of `radius_m` turning to
/// `side` (+1 left, -1 right).
Road arc_road(double radius_m, double side) {
  std::vector<Vec2> v;
  for (int i = -5; i <= 120; ++i) v.push_back({radius_m * std::sin(i / radius_m), side * radius_m * (1 - std::cos(i / radius_m))});
  return Road(v, Vec2{0, 0});
}

/// A planned chain re-checked every 2 cm in the plane: clear of every keep-out circle, within the
/// heading limit from the road's direction, within k_max by the curvature of three neighbouring
/// points, and back on the global path at its end. Returns the samples.
std::vector<PathSample> expect_within_limits_in_the_plane(const PlanningProblem& p, const ChainPlanResult& r, int trial) {
  const KnotChain chain = ChainFitness(p).chain(r.params);
  const std::vector<PathSample> w = p.road ? chain.sample_on(*p.road, 0.02) : chain.sample(0.02);
  double worst_k = 0.0;
  for (std::size_t i = 1; i + 1 < w.size(); ++i) {
    for (const RiskPoint& risk : p.risks)
      EXPECT_GT(distance(w[i].position, risk.position), keep_out_m(risk, p.vehicle) - 1e-9) << "trial " << trial;
    EXPECT_LE(std::abs(w[i].heading), p.vehicle.max_heading_rad + 1e-9) << "trial " << trial;
    const Vec2 a = w[i - 1].position, b = w[i].position, c = w[i + 1].position;
    worst_k = std::max(worst_k, 2.0 * std::abs(cross(b - a, c - a)) / (distance(a, b) * distance(b, c) * distance(a, c)));
  }
  EXPECT_LE(worst_k, max_curvature(p.vehicle) * 1.01) << "trial " << trial;
  EXPECT_NEAR(w.back().road ? w.back().road->offset_m : w.back().position.y, 0.0, 1e-9) << "trial " << trial;
  return w;
}

/// `count` risks about 14 m apart from `from_m` along the road, -3..3 m off it;
/// one risk alone on a straight road gets a radius of its own (the chain's; alone, the paper's).
void add_random_risks(PlanningProblem& p, int count, double from_m, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int i = 0; i < count; ++i) {
    const double s = from_m + 14.0 * i + 6.0 * unit(rng), d = -3.0 + 6.0 * unit(rng);
    const Vec2 at = p.road ? p.road->to_cartesian(s, d) : Vec2{s, d};
    p.risks.push_back({at, 0.5 + 2.0 * unit(rng), 0.02 + 0.1 * unit(rng)});
  }
  if (count == 1 && !p.road) p.risks.front().radius_m = 2.7;
}

/// A road bending either way on a random radius in [least_m, least_m + range_m) (the radius drawn
/// first, then the side).
Road random_arc_road(double least_m, double range_m, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double radius = least_m + range_m * unit(rng), side = unit(rng) < 0.5 ? 1.0 : -1.0;
  return arc_road(radius, side);
}

/// Plans `p`; where planned, re-checks it densely (expect_within_limits_in_the_plane) and returns
/// its samples, else records the failure of `trial`.
std::optional<std::vector<PathSample>> planned_within_limits(const PlanningProblem& p, int trial) {
  const ChainPlanResult r = plan_chain(p, OptimizerSettings{});
  if (r.status != PlanStatus::planned) {
    ADD_FAILURE() << "trial " << trial << ": " << (r.reasons.empty() ? "" : r.reasons[0]);
    return std::nullopt;
  }
  if (p.vehicle.max_steer_rate_rad_s)
    EXPECT_LE(r.evaluation.metrics.max_steer_rate_rad_s, *p.vehicle.max_steer_rate_rad_s) << "trial " << trial;
  return expect_within_limits_in_the_plane(p, r, trial);
}

// Property sweep (issue #16): random problems with 1 to 4 risks, on a straight global path or on
// a road bending either way (radius 30 to 200 m), every planned path re-checked densely.
TEST(ChainPlannerTest, RandomRisksOnStraightAndBendingRoadsPlanWithinEveryLimit) {
  std::mt19937_64 rng(20261218);
  int planned = 0;
  for (int trial = 0; trial < 12; ++trial) {
    PlanningProblem p;
    if (trial % 3 != 0) p.road = random_arc_road(30.0, 170.0, rng);
    add_random_risks(p, 1 + trial % 4, 12.0, rng);
    planned += planned_within_limits(p, trial).has_value();
  }
  EXPECT_EQ(planned, 12);
}

TEST(ChainPlannerTest, RandomStartStatesOnStraightAndBendingRoadsPlanWithinEveryLimit) {
  // Replans of the loop (docs/simulation.md): a vehicle off the road by up to 1 m, heading up to a
  // third of its limit from it and turning at up to a third of k_max more than its parallel,
  // 1-3 risks ahead of it, a steering-rate limit. Every plan starts in that state and keeps every
  // limit on dense samples in the plane.
  std::mt19937_64 rng(20261223);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int planned = 0;
  for (int trial = 0; trial < 12; ++trial) {
    PlanningProblem p;
    p.vehicle.max_steer_rate_rad_s = std::numbers::pi / 2;
    const double k_max = max_curvature(p.vehicle);
    if (trial % 2 == 1) p.road = random_arc_road(40.0, 160.0, rng);
    add_random_risks(p, 1 + trial % 3, 16.0, rng);
    p.start_state = {-1.0 + 2.0 * unit(rng), (unit(rng) - 0.5) * 0.67 * p.vehicle.max_heading_rad, (unit(rng) - 0.5) * 0.67 * k_max};
    const std::optional<std::vector<PathSample>> planned_samples = planned_within_limits(p, trial);
    if (!planned_samples) continue;
    ++planned;
    const std::vector<PathSample>& w = *planned_samples;
    const double k_road = p.road ? p.road->at(0.0).curvature : 0.0, d0 = p.start_state.offset_m;
    EXPECT_NEAR(p.road ? w.front().road->offset_m : w.front().position.y, d0, 1e-12) << "trial " << trial;
    EXPECT_NEAR(w.front().heading, p.start_state.heading_rad, 1e-9) << "trial " << trial;
    EXPECT_NEAR(w.front().curvature, p.start_state.curvature + k_road / (1 - k_road * d0), 1e-9) << "trial " << trial;
  }
  EXPECT_EQ(planned, 12);
}

TEST(ChainPlannerTest, SameSeedSameResult) {
  const PlanningProblem problem = two_risks_on_opposite_sides();
  OptimizerSettings s;
  s.iga.seed = 7;
  const ChainPlanResult a = plan_chain(problem, s), b = plan_chain(problem, s);
  EXPECT_EQ(a.params.offsets_m, b.params.offsets_m);
  EXPECT_EQ(a.params.exit_length_m, b.params.exit_length_m);
  EXPECT_EQ(a.evaluation.metrics.risk, b.evaluation.metrics.risk);
  EXPECT_EQ(a.optimizer.evaluations, b.optimizer.evaluations);
}

TEST(ChainPlannerTest, ThreadCountDoesNotChangeThePlan) {
  const PlanningProblem problem = two_risks_on_opposite_sides();
  OptimizerSettings s;
  s.threads = 1;
  const ChainPlanResult one = plan_chain(problem, s);
  s.threads = 0;
  const ChainPlanResult all = plan_chain(problem, s);
  EXPECT_EQ(all.params.offsets_m, one.params.offsets_m);
  EXPECT_EQ(all.params.exit_length_m, one.params.exit_length_m);
  EXPECT_EQ(all.optimizer.evaluations, one.optimizer.evaluations);
}

TEST(ChainPlannerTest, ARiskFarAsideCostsLessThanOneOnThePath) {
  // The same two risks, the second moved 20 m aside: the chain need not swing around it, and the
  // summed risk is lower.
  PlanningProblem near = two_risks_on_opposite_sides(), far = near;
  far.risks[1].position.y = -20.0;
  OptimizerSettings s;
  const ChainPlanResult a = plan_chain(near, s), b = plan_chain(far, s);
  ASSERT_EQ(a.status, PlanStatus::planned);
  ASSERT_EQ(b.status, PlanStatus::planned);
  expect_within_limits(b, far);
  EXPECT_LT(b.evaluation.metrics.risk, a.evaluation.metrics.risk);
}

TEST(ChainPlannerTest, PlansAScenarioWithRiskClasses) {
  // A mine (its own 3.5 m keep-out) and a fire from risk_classes, read as a library user would.
  const Scenario s = parse_scenario(R"yaml(
start: [0, 0]
risk_classes:
  mine: {peak: 2.0, decay: 0.1, radius_m: 3.5}
  fire: {peak: 1.0, decay: 0.05}
risks:
  - {position: [12, 1.5], class: mine}
  - {position: [27, -1.5], class: fire}
vehicle: {wheelbase_m: 3.0, max_lateral_accel_g: 0.4, speed_mps: 4.0, radius_m: 2.7}
)yaml");
  const ChainPlanResult r = plan_chain(s.problem, s.optimizer);
  ASSERT_EQ(r.status, PlanStatus::planned) << (r.reasons.empty() ? "" : r.reasons[0]);
  expect_within_limits(r, s.problem);
  EXPECT_GT(ChainFitness(s.problem).chain(r.params).min_distance_to(s.problem.risks[0].position).value, 3.5);
}

}  // namespace
}  // namespace riskpath
