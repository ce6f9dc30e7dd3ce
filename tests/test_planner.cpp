// The planner end to end on the paper's scenarios (docs/model.md §7) and independent re-checks.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

#include "riskpath/plan/budget.hpp"
#include "riskpath/plan/planner.hpp"

namespace riskpath {
namespace {

constexpr double deg = std::numbers::pi / 180.0;

PlanningProblem paper_problem(Vec2 risk) {
  PlanningProblem p;
  p.risks = {{risk, 1.0, 0.02}};
  p.vehicle.max_lateral_accel_mps2 = 4.0;  // 0.4 g with g = 10, as the paper's 0.31
  p.vehicle.curvature_model = CurvatureModel::paper;
  return p;
}

// Dense, independent re-check of a planned path: 20001 samples per quintic.
void expect_within_limits(const PlanResult& r, const PlanningProblem& problem, double k_max) {
  const AvoidancePath path = path_of(problem, r.params);
  for (const BezierCurve* q : {&path.first(), &path.second()}) {
    for (int i = 0; i <= 20000; ++i) {
      const double u = i / 20000.0;
      ASSERT_LE(std::abs(q->curvature(u)), k_max * (1 + 1e-12)) << "u " << u;
      ASSERT_LE(std::abs(q->heading(u)), problem.vehicle.max_heading_rad * (1 + 1e-12)) << "u " << u;
      ASSERT_GT(distance(q->point(u), problem.risks.front().position), problem.vehicle.radius_m) << "u " << u;
    }
  }
}

struct PaperCase {
  const char* name;
  Vec2 risk;
  double published_edge;    // docs/model.md §7, risk of the published points, K edge to edge
  double published_center;  // the same, K centre to centre
  Algorithm algorithm;
};

void PrintTo(const PaperCase& c, std::ostream* os) { *os << c.name << "/" << to_string(c.algorithm); }

class PaperScenario : public ::testing::TestWithParam<PaperCase> {};

TEST_P(PaperScenario, EverySeedBeatsThePublishedPath) {
  const PaperCase& c = GetParam();
  const PlanningProblem problem = paper_problem(c.risk);
  const double k_max = max_curvature(problem.vehicle);
  std::vector<double> risks;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    OptimizerSettings s;
    s.algorithm = c.algorithm;
    s.iga.seed = seed;
    const PlanResult r = plan(problem, s);
    ASSERT_EQ(r.status, PlanStatus::planned) << c.name << " seed " << seed;
    EXPECT_TRUE(r.reasons.empty());
    EXPECT_LT(r.evaluation.metrics.risk, c.published_edge) << c.name << " seed " << seed;
    expect_within_limits(r, problem, k_max);
    risks.push_back(r.evaluation.metrics.risk);
  }
  std::sort(risks.begin(), risks.end());
  ::testing::Test::RecordProperty("median_risk", std::to_string(risks[4]));
}

TEST_P(PaperScenario, BeatsThePublishedPathUnderTheCentreConvention) {
  const PaperCase& c = GetParam();
  PlanningProblem problem = paper_problem(c.risk);
  problem.risk_distance = RiskDistance::center;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    OptimizerSettings s;
    s.algorithm = c.algorithm;
    s.iga.seed = seed;
    const PlanResult r = plan(problem, s);
    ASSERT_EQ(r.status, PlanStatus::planned);
    EXPECT_LT(r.evaluation.metrics.risk, c.published_center) << c.name << " seed " << seed;
  }
}

INSTANTIATE_TEST_SUITE_P(Paper, PaperScenario,
                         ::testing::Values(PaperCase{"scenario1", {10, 0}, 21.6041, 20.4684, Algorithm::iga},
                                           PaperCase{"scenario2", {8, -6}, 16.2339, 15.3805, Algorithm::iga},
                                           PaperCase{"scenario1", {10, 0}, 21.6041, 20.4684, Algorithm::fast},
                                           PaperCase{"scenario2", {8, -6}, 16.2339, 15.3805, Algorithm::fast}),
                         [](const auto& info) {
                           return std::string(info.param.name) + "_" + to_string(info.param.algorithm);
                         });

TEST(PlannerTest, SameSeedSameResult) {
  const PlanningProblem problem = paper_problem({10, 0});
  for (Algorithm algorithm : {Algorithm::fast, Algorithm::iga}) {
  OptimizerSettings s;
  s.algorithm = algorithm;
  s.iga.seed = 77;
  s.iga.generations = 40;
  const PlanResult a = plan(problem, s);
  const PlanResult b = plan(problem, s);
  EXPECT_EQ(a.optimizer.best, b.optimizer.best);
  EXPECT_EQ(a.evaluation.metrics.risk, b.evaluation.metrics.risk);
  ASSERT_EQ(a.optimizer.history.size(), b.optimizer.history.size());
  for (std::size_t i = 0; i < a.optimizer.history.size(); ++i)
    EXPECT_EQ(a.optimizer.history[i].best_objective, b.optimizer.history[i].best_objective);
  EXPECT_EQ(a.optimizer.evaluations, b.optimizer.evaluations);
  }
}

TEST(PlannerTest, TimeBudgetReturnsTheBestFeasiblePathInTime) {
  const PlanningProblem problem = paper_problem({10, 0});
  OptimizerSettings s;
  s.algorithm = Algorithm::iga;
  s.iga.generations = 100000;  // far more than fits in the budget (5e6 evaluations, under the 1e7 cap)
  s.time_budget_ms = 30.0;
  const PlanResult r = plan(problem, s);
  EXPECT_FALSE(r.converged);
  EXPECT_FALSE(r.optimizer.converged);
  EXPECT_LT(r.optimizer.generations, 100000);
  EXPECT_EQ(r.status, PlanStatus::planned);
  // Without a budget the same settings converge (here: run their generations out).
  s.iga.generations = 20;
  s.time_budget_ms = 0.0;
  EXPECT_TRUE(plan(problem, s).converged);
}

/// The README's vehicle: wheelbase 3 m, 0.4 g, the default lateral_accel model, R_V 2.7 m, risk
/// 10 m ahead on the global path, no corridor.
PlanningProblem readme_vehicle(double speed_mps) {
  PlanningProblem p;
  p.risks = {{{10, 0}, 1.0, 0.02}};
  p.vehicle.speed_mps = speed_mps;
  return p;
}

TEST(PlannerTest, ThreadCountDoesNotChangeThePlan) {
  // The local searches side by side (the default, all cores), on one thread, and with 3 asked (the
  // machine's pool here): the same plan bit for bit, also where the escalation runs to its end
  // (the README vehicle at 6 m/s has no feasible path).
  for (const PlanningProblem& problem : {paper_problem({10, 0}), paper_problem({8, -6}), readme_vehicle(6.0)}) {
    OptimizerSettings s;
    s.threads = 1;
    const PlanResult one = plan(problem, s);
    for (unsigned threads : {0u, 3u}) {
      s.threads = threads;
      const PlanResult many = plan(problem, s);
      EXPECT_EQ(many.optimizer.best, one.optimizer.best) << threads << " threads";
      EXPECT_EQ(many.optimizer.evaluations, one.optimizer.evaluations) << threads << " threads";
      EXPECT_EQ(many.evaluation.metrics.risk, one.evaluation.metrics.risk) << threads << " threads";
      EXPECT_EQ(many.status, one.status);
    }
  }
}

TEST(PlannerTest, ReadmeVehiclePlansOnEverySeedUpTo575MetresPerSecond) {
  // Regression (issue #12): the GA + COBYLA default planner said "no feasible path" on 5 of 40
  // seeds at 4 m/s, 10 of 20 at 4.5, 16 of 20 at 5 and 20 of 20 at 5.5 m/s.
  for (double speed = 3.5; speed <= 5.76; speed += 0.25) {
    const PlanningProblem problem = readme_vehicle(speed);
    const double k_max = max_curvature(problem.vehicle);
    for (std::uint64_t seed = 1; seed <= 100; ++seed) {
      OptimizerSettings s;
      s.iga.seed = seed;
      const PlanResult r = plan(problem, s);
      ASSERT_EQ(r.status, PlanStatus::planned) << speed << " m/s, seed " << seed;
      if (seed == 1) expect_within_limits(r, problem, k_max);
    }
  }
}

TEST(PlannerTest, Scenario1InA15MetreCorridorPlansOnEverySeed) {
  // Regression (issue #12): seeds 8 and 22 said "no feasible path".
  PlanningProblem problem = paper_problem({10, 0});
  problem.corridor = Corridor{15.0, 15.0};
  for (std::uint64_t seed = 1; seed <= 100; ++seed) {
    OptimizerSettings s;
    s.iga.seed = seed;
    EXPECT_EQ(plan(problem, s).status, PlanStatus::planned) << "seed " << seed;
  }
}

/// A suite scenario's vehicle, in its file's units (g = 9.80665 m/s^2).
struct SuiteVehicle {
  double wheelbase_m, max_lateral_accel_g, speed_mps, radius_m, max_heading_deg;
  CurvatureModel curvature_model = CurvatureModel::lateral_accel;
};

/// A suite scenario's problem: one risk (edge distance), an optional corridor, the vehicle.
PlanningProblem suite_problem(const RiskPoint& risk, std::optional<Corridor> corridor, const SuiteVehicle& v) {
  PlanningProblem problem;
  problem.risks = {risk};
  problem.corridor = corridor;
  problem.vehicle.wheelbase_m = v.wheelbase_m;
  problem.vehicle.max_lateral_accel_mps2 = v.max_lateral_accel_g * 9.80665;
  problem.vehicle.speed_mps = v.speed_mps;
  problem.vehicle.radius_m = v.radius_m;
  problem.vehicle.max_heading_rad = v.max_heading_deg * deg;
  problem.vehicle.curvature_model = v.curvature_model;
  return problem;
}

/// Seeds 1..10 of the default planner each plan within `share` of `best_known`.
void expect_every_seed_near(const PlanningProblem& problem, double best_known, double share) {
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    OptimizerSettings s;
    s.iga.seed = seed;
    const PlanResult r = plan(problem, s);
    ASSERT_EQ(r.status, PlanStatus::planned) << "seed " << seed;
    EXPECT_LE(r.evaluation.metrics.risk / best_known - 1.0, share) << "seed " << seed;
  }
}

TEST(PlannerTest, ReachesAnOptimumOnTheEdgeWhereX1MeetsX2) {
  // Regression (issue #12): suite scenario speed-003, a slow vehicle whose best path runs at its
  // heading limit with x1 = x2 (Fit4's order active). COBYLA stalled short of the edge, where the
  // score fell off a cliff as x2 crossed x1: 0.65% over the best known at the median of seeds
  // 1..10, 2.2% at worst.
  const PlanningProblem problem = suite_problem({{61.838962, -3.455362}, 2.910523, 0.237215}, std::nullopt,
                                                {1.120664, 0.601325, 1.85749, 2.714887, 46.728033});
  const double best_known = 0.006698903399724972;  // bench/suite/best_known.json
  expect_every_seed_near(problem, best_known, 1e-3);
}

TEST(PlannerTest, BothWaysPastAnOffPathRiskAreSearched) {
  // Regression (issue #12): corridor-010 of a fresh draw of the suite's generator (seed
  // 20261223), a risk 3.3 m to the right under a corridor that allows no left at all. The best
  // samples all passed the risk on one side, the starts with them, and seeds 7 and 10 ended 1.07%
  // over the best known, past it on the other; now the best of each side starts a search.
  const PlanningProblem problem = suite_problem({{57.144746, -3.260248}, 2.561987, 0.0217105}, Corridor{0.0, 12.387136},
                                                {3.296179, 0.407664, 10.347522, 2.621924, 57.021789});
  const double best_known = 173.78106926092494;  // long runs of four optimisers (docs/suite.md's method)
  expect_every_seed_near(problem, best_known, 1e-3);
}

TEST(PlannerTest, BothSidesOfARiskNearThePathRunToTheLastRound) {
  // Regression (issue #12): envelope-130 of a fresh draw of the suite's generator (seed 777) and
  // envelope-173 of another (seed 4242), a risk 0.27 m and 0.06 m off the path: the two sides'
  // basins end 3.5% apart, and on seed 4 and seed 3 the halving kept the dearer side (its search
  // ran ahead early) and dropped the other; now the last round also runs the best search on the
  // other side, and the better is polished.
  const PlanningProblem near = suite_problem({{54.380174, 0.273073}, 1.004766, 0.0989469}, std::nullopt,
                                             {2.336614, 0.573522, 9.861035, 2.024208, 47.512896, CurvatureModel::paper});
  expect_every_seed_near(near, 4.518040713387664, 1e-3);  // long runs of four optimisers (docs/suite.md's method)
  const PlanningProblem nearer =
      suite_problem({{18.409989, 0.057888}, 0.141898, 0.4198317}, Corridor{20.911101, 17.376637},
                    {1.886042, 0.471882, 3.854107, 2.116407, 36.887085, CurvatureModel::paper});
  expect_every_seed_near(nearer, 0.1254175830051747, 1e-3);  // the suite's method, 4 planner seeds
}

TEST(PlannerTest, TheEscalationRunsBothRoundsWhereBothSidesOfTheRiskAreOpen) {
  // Regression (issue #12): suite scenario sliver-speed-012, infeasible without a proof, its risk
  // 0.4 m off the path. With the other side's search in every last round, the escalation's
  // second round no longer fitted its budget and was skipped (about 6 100 evaluations instead of
  // 15 300); that search serves the choice between feasible basins, and the escalation rounds,
  // which seek any feasible path, run without it.
  const PlanningProblem problem = suite_problem({{5.870871, 0.399397}, 0.705879, 0.0867639}, std::nullopt,
                                                {2.374115, 0.488874, 3.516633, 3.963496, 49.683415});
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    OptimizerSettings s;
    s.iga.seed = seed;
    const PlanResult r = plan(problem, s);
    ASSERT_EQ(r.status, PlanStatus::infeasible) << "seed " << seed;
    EXPECT_GT(r.optimizer.evaluations, 14000) << "seed " << seed;  // both rounds: 15 350-15 900 measured
    const double last_round = 135;  // the normal round's last search, 40 x 1.5^3 (rounded up)
    EXPECT_LE(static_cast<double>(r.optimizer.evaluations),
              fast_evaluation_count(s.fast) + last_round + s.fast.escalation_evaluations)
        << "seed " << seed;
  }
}

TEST(PlannerTest, AScoreThatPassesWhatTheExactReportRejectsStillEndsWithAPath) {
  // Regression (issue #12): envelope-113 of a fresh draw of the suite's generator (seed 777), a
  // slow vehicle whose best path turns at its curvature limit and grazes a keep-out circle of
  // 3.9 m. The sampled score passed paths the exact report put 0.2-0.8 mm inside the circle; the
  // back-off polished against a radius grown by that first excess only, and each polish pressed
  // 2.5 mm into the score's error again, or ended with nothing feasible: "no feasible path" on 9
  // of 10 seeds, where a path with 6% to spare on every limit exists.
  const PlanningProblem problem = suite_problem({{9.487828, -0.375993}, 0.293717, 0.0052619},
                                                Corridor{12.221992, 11.598704}, {1.11243, 0.534954, 1.13557, 3.896537, 40.5648});
  const double best_known = 5.91788973895364;  // long runs of four optimisers (docs/suite.md's method)
  expect_every_seed_near(problem, best_known, 1e-3);
}

TEST(PlannerTest, ReachesAnOptimumWithSeveralSteeringRatePeaksAtTheLimit) {
  // Regression (issues #12, #15): steer-rate-007 of a fresh draw of the suite's generator (seed
  // 4242), a slow vehicle with a 56 deg/s steering-rate limit, whose best path holds three peaks
  // of the rate at the limit on each quintic. COBYLA followed only the largest, whose kink where
  // the largest changes stalled it: 0.3-2.5% over this problem's best known on seeds 1..10 (the
  // problem from the file's path-frame numbers; the file itself, in its own frame, gave 1.0-4.6%
  // over the draw's weaker best known); one margin per window of u, as for the curvature and the
  // heading, lets it follow each peak.
  PlanningProblem problem = suite_problem({{7.223243, 1.470122}, 0.191867, 0.3847904}, std::nullopt,
                                          {3.707872, 0.32524, 2.578919, 1.418679, 32.321392, CurvatureModel::paper});
  problem.vehicle.max_steer_rate_rad_s = 55.90224 * deg;
  const double best_known = 1.0198460466327677;  // the suite's method (docs/suite.md), seeds 1..8
  expect_every_seed_near(problem, best_known, 1e-3);
}

TEST(PlannerTest, ASteeringRateLimitHoldsOnDenseWaypoints) {
  // Regression (issue #15): the optimal path of scenario 1 asks for ~1e5 deg/s of steering at its
  // start. With 90 deg/s, the rate from the waypoints' curvature, by differences of
  // delta = atan(L k) over 5 mm, stays within the limit (to the differences' error), and reaches it.
  PlanningProblem problem = paper_problem({10, 0});
  const double wheelbase = problem.vehicle.wheelbase_m, speed = problem.vehicle.speed_mps;
  EXPECT_GT(plan(problem, OptimizerSettings{}).evaluation.metrics.max_steer_rate_rad_s, 1000 * deg);
  const double limit = 90 * deg;
  problem.vehicle.max_steer_rate_rad_s = limit;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    OptimizerSettings s;
    s.iga.seed = seed;
    const PlanResult r = plan(problem, s);
    ASSERT_EQ(r.status, PlanStatus::planned) << "seed " << seed;
    EXPECT_LE(r.evaluation.metrics.max_steer_rate_rad_s, limit);
    const std::vector<PathSample> w = path_of(problem, r.params).sample(0.005);
    double fastest = 0.0;
    for (std::size_t i = 1; i < w.size(); ++i) {
      const double ds = w[i].s - w[i - 1].s;
      if (ds < 1e-3) continue;  // the short step at P5
      const double change = std::atan(wheelbase * w[i].curvature) - std::atan(wheelbase * w[i - 1].curvature);
      fastest = std::max(fastest, speed * std::abs(change) / ds);
    }
    EXPECT_LE(fastest, limit * 1.001) << "seed " << seed;
    EXPECT_GT(fastest, limit * 0.99) << "seed " << seed;
  }
}

TEST(PlannerTest, PlansFromAStartStateOffTheGlobalPath) {
  // Left and right of the global path, heading towards and away from it, turning either way: the
  // path starts at the state (to 1e-9), keeps every limit on dense samples, and rejoins.
  const StartState states[] = {{0.8, 12 * deg, 0.05}, {-1.5, -20 * deg, -0.1}, {1.0, -15 * deg, 0.08}, {-0.5, 25 * deg, 0.0}};
  for (const StartState& state : states) {
    PlanningProblem problem = paper_problem({10, 0});
    problem.start_state = state;
    problem.vehicle.max_steer_rate_rad_s = 90 * deg;
    const PlanResult r = plan(problem, OptimizerSettings{});
    ASSERT_EQ(r.status, PlanStatus::planned) << state.offset_m;
    const AvoidancePath path = path_of(problem, r.params);
    EXPECT_NEAR(path.first().point(0.0).y, state.offset_m, 1e-9);
    EXPECT_NEAR(path.first().heading(0.0), state.heading_rad, 1e-9);
    EXPECT_NEAR(path.first().curvature(0.0), state.curvature, 1e-9);
    EXPECT_NEAR(path.second().point(1.0).y, 0.0, 1e-12);
    expect_within_limits(r, problem, max_curvature(problem.vehicle));
  }
}

TEST(PlannerTest, AProvenInfeasibleProblemSkipsTheEscalationAndSaysWhy) {
  // Within a 0.5 m corridor no h clears the 2.7 m circle at x = 10: the argument proves it, and
  // the normal budget alone finds the closest candidate (at most 0.5 m from the centre).
  PlanningProblem problem = paper_problem({10, 0});
  problem.corridor = Corridor{0.5, 0.5};
  const OptimizerSettings s;
  const PlanResult r = plan(problem, s);
  ASSERT_EQ(r.status, PlanStatus::infeasible);
  EXPECT_EQ(r.argument.rfind("proven: ", 0), 0u) << r.argument;
  EXPECT_LE(static_cast<double>(r.optimizer.evaluations), fast_evaluation_count(s.fast));
  EXPECT_GT(r.evaluation.metrics.min_distance_m, 0.45);
  ASSERT_FALSE(r.reasons.empty());
  EXPECT_NE(r.reasons.front().find("min distance"), std::string::npos) << r.reasons.front();
}

TEST(PlannerTest, InfeasibleResultIsTheClosestCandidateFound) {
  // The README vehicle at 6 m/s: no optimiser here finds a path. The result is the candidate that
  // misses the limits least, with its exact report: within 1% of the curvature limit and 2 cm of
  // the clearance (0.45% and 1.3 cm measured), the near miss a user needs to see.
  const PlanningProblem problem = readme_vehicle(6.0);
  OptimizerSettings s;
  const PlanResult r = plan(problem, s);
  ASSERT_EQ(r.status, PlanStatus::infeasible);
  ASSERT_FALSE(r.evaluation.violations.empty());
  EXPECT_EQ(r.reasons.size(), r.evaluation.violations.size());
  const PathMetrics& m = r.evaluation.metrics;
  EXPECT_LT(m.max_curvature, 1.01 * max_curvature(problem.vehicle));
  EXPECT_GT(m.min_distance_m, problem.vehicle.radius_m - 0.02);
  EXPECT_LE(m.max_heading_rad, problem.vehicle.max_heading_rad);
  for (const Violation& v : r.evaluation.violations)
    EXPECT_TRUE(v.limit == "max_curvature" || v.limit == "min_distance") << v.describe();
  // The reach bound leaves h here, so nothing is proven: the planner escalated before its verdict.
  EXPECT_TRUE(r.argument.empty()) << r.argument;
  EXPECT_GT(static_cast<double>(r.optimizer.evaluations), fast_evaluation_count(s.fast));
}

}  // namespace
}  // namespace riskpath
