// The fitness of a knot chain past several risks (docs/model.md §12): the paper's path as its
// one-risk case, the sampled score against the exact report, and the checks of every risk.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "riskpath/error.hpp"
#include "riskpath/model/chain_fitness.hpp"
#include "riskpath/model/fitness.hpp"

namespace riskpath {
namespace {

PlanningProblem paper_vehicle() {
  PlanningProblem p;
  p.vehicle.max_lateral_accel_mps2 = 4.0;  // 0.4 g with g = 10, the paper's k_max 0.31
  p.vehicle.curvature_model = CurvatureModel::paper;
  return p;
}

TEST(ChainFitnessTest, OneRiskWithAMirroredExitIsThePapersPath) {
  // Scenario 1's published curve (docs/model.md §7) as a chain: Q1 into the knot at the risk, and
  // an exit that is Q2 (P6..P9 at 20 - x4, 20 - x3, 20 - x2, 20 - x1).
  PlanningProblem problem = paper_vehicle();
  problem.risks = {{{10, 0}, 1.0, 0.02}};
  const AvoidanceParams a{0.967, 4.281, 4.055, 8.420, 5.227};
  const ChainParams c{{a.h},
                      {{a.x1 / 10, a.x2 / 10, a.x3 / 10, a.x4 / 10},
                       {(10 - a.x4) / 10, (10 - a.x3) / 10, (10 - a.x2) / 10, (10 - a.x1) / 10}},
                      10.0};
  const Evaluation paper = Fitness(problem).evaluate(a);
  const Evaluation chain = ChainFitness(problem).evaluate(c);
  EXPECT_NEAR(chain.metrics.risk / paper.metrics.risk, 1.0, 1e-12);
  EXPECT_NEAR(chain.metrics.length_m, paper.metrics.length_m, 1e-9);
  EXPECT_NEAR(chain.metrics.max_curvature, paper.metrics.max_curvature, 1e-12);
  EXPECT_NEAR(chain.metrics.max_heading_rad, paper.metrics.max_heading_rad, 1e-12);
  EXPECT_NEAR(chain.metrics.min_distance_m, paper.metrics.min_distance_m, 1e-12);
  EXPECT_EQ(chain.feasible(), paper.feasible());
}

TEST(ChainFitnessTest, ScoreAgreesWithTheExactReport) {
  // Random problems with 2..4 risks aside and random chains of small offsets, most feasible.
  std::mt19937_64 rng(16);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int both_feasible = 0, disagree = 0, candidates = 0;
  for (int trial = 0; trial < 10; ++trial) {
    PlanningProblem problem = paper_vehicle();
    problem.vehicle.radius_m = 1.0 + unit(rng);
    const int risks = 2 + trial % 3;
    for (int i = 0; i < risks; ++i) {
      const double side = i % 2 ? -1.0 : 1.0;
      problem.risks.push_back({{8.0 + 12.0 * i + 4.0 * unit(rng), side * (4.0 + 4.0 * unit(rng))}, 0.5 + unit(rng),
                               0.01 + 0.1 * unit(rng)});
    }
    const ChainFitness f(problem);
    const std::size_t knots = f.knot_x_m().size();
    for (int i = 0; i < 200; ++i, ++candidates) {
      ChainParams c;
      for (std::size_t k = 0; k < knots; ++k) c.offsets_m.push_back(3.0 * unit(rng) - 1.5);
      for (std::size_t k = 0; k <= knots; ++k) {
        double q[4] = {unit(rng), unit(rng), unit(rng), unit(rng)};
        std::sort(q, q + 2), std::sort(q + 2, q + 4);
        c.shapes.push_back({q[0], q[1], q[2], q[3]});
      }
      c.exit_length_m = f.knot_x_m().back() * (0.3 + 0.7 * unit(rng));
      const Score score = f.score(f.to_genes(c));
      const Evaluation e = f.evaluate(c);
      disagree += score.feasible() != e.feasible();
      if (score.feasible() && e.feasible()) {
        ++both_feasible;
        EXPECT_NEAR(score.objective / e.metrics.risk, 1.0, 1e-4) << trial << " " << i;
      }
    }
  }
  EXPECT_GE(both_feasible, 100);  // 152 of 2000 (measured): enough to compare the risk
  // The score samples its limits; the planner confirms with the exact report and tightens where
  // they disagree. On these candidates they do not (measured: 0 of 2000).
  EXPECT_LE(disagree, candidates / 100);
}

TEST(ChainFitnessTest, EveryRiskIsCheckedWithItsOwnKeepOutRadius) {
  PlanningProblem problem = paper_vehicle();
  problem.risks = {{{10, 3}, 1.0, 0.05}, {{25, -3}, 1.0, 0.05, 4.0}};
  const ChainFitness f(problem);
  ASSERT_EQ(f.knot_x_m().size(), 2u);
  // Along the global path: 3 m from each centre, clear of the first (R_V 2.7 m), inside the
  // second's 4 m.
  const ChainParams straight{{0.0, 0.0}, {{}, {}, {}}, 10.0};
  const Evaluation e = f.evaluate(straight);
  ASSERT_EQ(e.violations.size(), 1u);
  EXPECT_EQ(e.violations[0].limit, "min_distance");
  EXPECT_NEAR(e.violations[0].value, 3.0, 1e-9);
  EXPECT_DOUBLE_EQ(e.violations[0].bound, 4.0);
  EXPECT_FALSE(f.score(f.to_genes(straight)).feasible());
  // The risk is the sum of both fields: each alone gives part of it.
  PlanningProblem first = problem, second = problem;
  first.risks.resize(1), second.risks.erase(second.risks.begin());
  const ChainParams one{{0.0}, {{}, {}}, 25.0};
  const double sum = ChainFitness(first).evaluate(one).metrics.risk;
  EXPECT_GT(e.metrics.risk, sum);
}

TEST(ChainFitnessTest, BadRisksNameTheField) {
  const auto expect_error = [](const PlanningProblem& p, const std::string& field) {
    try {
      ChainFitness f(p);
      FAIL() << "no error for " << field;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  };
  PlanningProblem p = paper_vehicle();
  expect_error(p, "risks");
  p.risks = {{{10, 0}, 1.0, 0.02}, {{-5, 0}, 1.0, 0.02}};
  expect_error(p, "risks[1].position");
  p.risks[1] = {{20, 0}, 1.0, 0.02, 0.0};
  expect_error(p, "risks[1].radius_m");
  p.risks[1] = {{20, 0}, -1.0, 0.02};
  expect_error(p, "risks[1].peak");
  // A keep-out circle that cuts the heading cone from the start: one of several, as the paper's
  // planner refuses its one (a hostile run found the chain planning it and saying "no path").
  p.risks = {{{3, 0}, 1.0, 0.1}, {{30, 0}, 1.0, 0.1}};
  expect_error(p, "risks[0].position = (3, 0) m: too close to avoid");
  p.risks = {{{10, 0}, 1.0, 0.1}, {{30, 0}, 1.0, 0.1, 25.0}};
  expect_error(p, "risks[1].position = (30, 0) m: too close to avoid");
}

// Regression (hostile run): two risks 1 cm apart along the path each had a knot, and the segment
// between them could change offset only by turning far past k_max; no seed planned. A cluster of
// risks spanning at most a quarter of the least turning radius shares a knot at their mean abscissa.
TEST(ChainFitnessTest, RisksCloserThanAQuarterTurningRadiusShareAKnot) {
  PlanningProblem p = paper_vehicle();
  const double quarter = 0.25 / max_curvature(p.vehicle);
  p.risks = {{{15, 1}, 1.0, 0.05}, {{15.01, 1}, 1.0, 0.05}, {{15.01 + 0.9 * quarter, -1}, 1.0, 0.05},
             {{15.01 + 1.8 * quarter, 1}, 1.0, 0.05}, {{30, 0}, 1.0, 0.05}};
  const ChainFitness f(p);
  ASSERT_EQ(f.knot_x_m().size(), 3u);
  EXPECT_NEAR(f.knot_x_m()[0], (15 + 15.01 + 15.01 + 0.9 * quarter) / 3, 1e-12);
  // The fourth is within a quarter of the third but not of the cluster's first: a row of risks
  // each close to the one before does not collapse into one knot (a review found it did).
  EXPECT_NEAR(f.knot_x_m()[1], 15.01 + 1.8 * quarter, 1e-12);
  EXPECT_EQ(f.knot_x_m()[2], 30.0);
}

TEST(ChainFitnessTest, AnExitOfNoLengthNamesTheField) {
  PlanningProblem p = paper_vehicle();
  p.risks = {{{10, 3}, 1.0, 0.05}, {{25, -3}, 1.0, 0.05}};
  const ChainFitness f(p);
  try {
    f.evaluate({{0.0, 0.0}, {{}, {}, {}}, 0.0});
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("exit_length_m = 0: must be > 0"), std::string::npos) << e.what();
  }
}

TEST(ChainFitnessTest, ScoreSeesACurvaturePeakWithinTheFirstGridStepOfASegment) {
  // Regression (chain suite on-path-002, seed 6): a last segment whose P1 lies 2% of its span
  // from P0 turns to 0.0991 1/m at u = 0.0055, inside the grid's first step; the score passed it
  // at the limit 0.0964 (its ladder samples were taken, not refined), the exact report did not.
  PlanningProblem p;
  p.vehicle.wheelbase_m = 2.69, p.vehicle.max_lateral_accel_mps2 = 0.58 * standard_gravity_mps2, p.vehicle.speed_mps = 7.68;
  p.vehicle.radius_m = 1.34, p.vehicle.max_heading_rad = 60.0 * std::numbers::pi / 180.0;
  p.risks = {{{8.685, -0.714}, 2.104, 0.124}, {{47.871, -0.852}, 0.551, 0.03}};
  const ChainFitness fitness(p);
  ChainParams params;
  params.offsets_m = {1.7385138016266772, 0.4880001339999893};
  params.shapes = {{0.07088209513655136, 0.5602514225276736, 0.4397700593535329, 0.9291195523823641},
                   {0.05402430500895106, 0.6455254890113808, 0.3556556388810298, 0.9460698989307939},
                   {0.021395992982185363, 0.797847874621729, 0.20174032932707459, 0.9786046663868941}};
  params.exit_length_m = 5.965503835618101;
  const Evaluation exact = fitness.evaluate(params);
  ASSERT_FALSE(exact.feasible());
  EXPECT_GT(exact.metrics.max_curvature, 1.02 * fitness.max_curvature());
  const Score score = fitness.score(fitness.to_genes(params));
  EXPECT_FALSE(score.feasible());
  // The curvature margins, [0, 8) (one per group of segments): the largest is the report's.
  const double largest = *std::max_element(score.margins.begin(), score.margins.begin() + 8);
  EXPECT_NEAR(largest + 1.0, exact.metrics.max_curvature / fitness.max_curvature(), 1e-6);
}

}  // namespace
}  // namespace riskpath
