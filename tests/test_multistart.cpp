// The generic multistart optimiser (successive-halving COBYLA): converges on a constrained problem
// with a known optimum, is deterministic, and validates its parameters.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include <tbb/task_arena.h>

#include "riskpath/error.hpp"
#include "optimize/detail/multistart.hpp"
#include "riskpath/optimize/multistart.hpp"

namespace riskpath {
namespace {

// Minimise |x - (3, 3, 3)|^2 subject to |x| <= 1 on [-2, 2]^3: the optimum is (3, 3, 3)/|(3,3,3)|
// scaled to the unit sphere, x* = (1, 1, 1)/sqrt(3), with objective (3 - 1/sqrt(3))^2 * 3.
Score sphere_problem(const std::vector<double>& x) {
  double f = 0.0, r2 = 0.0;
  for (double v : x) f += (v - 3.0) * (v - 3.0), r2 += v * v;
  Score s;
  s.objective = f;
  s.margins[0] = std::sqrt(r2) - 1.0;
  s.violation = std::max(0.0, s.margins[0]);
  s.margin = s.margins[0];
  return s;
}

const Bounds box{{-2, -2, -2}, {2, 2, 2}};
const std::vector<std::vector<double>> starts = {{-1.5, 1.0, 0.5}, {1.9, -1.9, 0.0}, {0.0, 0.0, -1.0}, {0.3, 0.3, 0.3}};

TEST(MultistartTest, NoStartsIsRefusedNotHalvedForEver) {
  // Regression: the halving ends where one start is left, and none never halves to one.
  EXPECT_THROW(detail::multistart(sphere_problem, box, {}, MultistartParams{}), Error);
  EXPECT_THROW(run_multistart(sphere_problem, box, {}, MultistartParams{}), Error);
}

TEST(MultistartTest, ConvergesToTheConstrainedOptimum) {
  MultistartParams p;
  p.first_step = 0.5;
  p.polish_step = 0.05;
  const OptimizerResult r = run_multistart(sphere_problem, box, starts, p);
  ASSERT_TRUE(r.best_score.feasible());
  const double expected = 3.0 * std::pow(3.0 - 1.0 / std::sqrt(3.0), 2);
  EXPECT_NEAR(r.best_score.objective, expected, 1e-6);
  for (double v : r.best) EXPECT_NEAR(v, 1.0 / std::sqrt(3.0), 1e-4);
  // Rounds: 4 starts, then 2, then 1, then the polish.
  EXPECT_EQ(r.history.size(), 4u);
  EXPECT_EQ(r.generations, 3);
}

Score unconstrained(double objective) {
  Score s;
  s.objective = objective;
  s.margins.fill(-1.0);
  s.margin = -1.0;
  return s;
}

// Rosenbrock's valley in the first two genes, its floor at (1, 1): a ridge along which COBYLA
// creeps, as along the several active limits of a far, steep field.
Score valley(const std::vector<double>& x) {
  return unconstrained(1e-3 + (1 - x[0]) * (1 - x[0]) + 100 * (x[1] - x[0] * x[0]) * (x[1] - x[0] * x[0]));
}

// A straight, narrow valley along x0 = x1, its floor at (1, 1): a polish that starts across it
// creeps along it.
Score straight_valley(const std::vector<double>& x) {
  const double across = x[0] - x[1], along = x[0] + x[1] - 2.0;
  return unconstrained(1e-3 + 1000.0 * across * across + along * along);
}

const Bounds plane{{-2, -2}, {2, 2}};

/// Steps for sphere_problem's unit circle.
MultistartParams sphere_steps() {
  MultistartParams p;
  p.first_step = 0.5;
  p.polish_step = 0.05;
  return p;
}

/// A polish too short for either valley, with neither its extension nor pattern moves.
MultistartParams short_polish() {
  MultistartParams p;
  p.first_evaluations = 10;
  p.polish_evaluations = 30;
  p.polish_extension_evaluations = 0;
  p.pattern_moves = 0;
  return p;
}

TEST(MultistartTest, ThePolishGoesOnWhileItStillImproves) {
  MultistartParams p = short_polish();
  const OptimizerResult stopped = run_multistart(valley, plane, {{-1.2, 1.0}}, p);
  p.polish_extension_evaluations = 3000;
  const OptimizerResult extended = run_multistart(valley, plane, {{-1.2, 1.0}}, p);
  // 5.57 after the polish (measured); the extension creeps down the valley to its floor.
  EXPECT_GT(stopped.best_score.objective, 5.0);
  EXPECT_LT(extended.best_score.objective, 0.05);
  EXPECT_GT(extended.evaluations, stopped.evaluations);
  EXPECT_LE(extended.evaluations, stopped.evaluations + 3000);
  // Where the polish has converged, nothing more is spent.
  MultistartParams q = sphere_steps();
  q.polish_extension_evaluations = 0;
  const OptimizerResult converged = run_multistart(sphere_problem, box, starts, q);
  q.polish_extension_evaluations = 300;
  EXPECT_EQ(run_multistart(sphere_problem, box, starts, q).evaluations, converged.evaluations);
}

TEST(MultistartTest, PatternMovesGoOnDownTheValley) {
  MultistartParams p = short_polish();
  const OptimizerResult polished = run_multistart(straight_valley, plane, {{-1.5, -1.0}}, p);
  p.pattern_moves = 10;
  const OptimizerResult moved = run_multistart(straight_valley, plane, {{-1.5, -1.0}}, p);
  // 9.71 after the polish, 0.0029 after the moves (measured): near the floor's 0.001.
  EXPECT_GT(polished.best_score.objective, 5.0);
  EXPECT_LT(moved.best_score.objective, 0.01);
  EXPECT_GT(moved.evaluations, polished.evaluations);
  EXPECT_LE(moved.evaluations, polished.evaluations + 10 * p.pattern_move_evaluations);
  // At an optimum the polish reached, the one move finds nothing and the moves stop.
  MultistartParams q = sphere_steps();
  q.pattern_moves = 0;
  const OptimizerResult converged = run_multistart(sphere_problem, box, starts, q);
  q.pattern_moves = 10;
  const OptimizerResult after = run_multistart(sphere_problem, box, starts, q);
  EXPECT_LE(after.evaluations, converged.evaluations + q.pattern_move_evaluations);
  EXPECT_LE(after.best_score.objective, converged.best_score.objective);
}

// Two basins: a round bowl (floor 0.3 at (-1, 0)) that a search converges in at once, and
// Rosenbrock's valley (floor 1e-3 at (1, 1)) that a search creeps down; a short first round ranks
// the bowl first.
Score bowl_or_valley(const std::vector<double>& x) {
  if (x[0] < 0) return unconstrained(0.3 + (x[0] + 1) * (x[0] + 1) + x[1] * x[1]);
  return valley(x);
}

TEST(MultistartTest, TheLastRoundAlsoRunsTheBestOfAnotherGroup) {
  MultistartParams p = short_polish();
  p.growth = 10;  // the last round: 100 evaluations a search
  const std::vector<std::vector<double>> two = {{-1.5, 0.5}, {0.05, 1.9}};
  const OptimizerResult halved = run_multistart(bowl_or_valley, plane, two, p);
  EXPECT_NEAR(halved.best_score.objective, 0.3, 1e-6);  // the valley's search was dropped
  const GroupFunction side = [](const std::vector<double>& x) { return x[0] >= 0 ? 1 : 0; };
  const OptimizerResult both = run_multistart(bowl_or_valley, plane, two, p, side);
  EXPECT_GE(both.best[0], 0.0);
  EXPECT_LT(both.best_score.objective, 0.25);  // 0.170 measured
  EXPECT_GT(both.evaluations, halved.evaluations);
  EXPECT_LE(both.evaluations, halved.evaluations + 100);
  // One group for all: the plain halving, bit for bit.
  const OptimizerResult one = run_multistart(bowl_or_valley, plane, two, p, [](const std::vector<double>&) { return 0; });
  EXPECT_EQ(one.best, halved.best);
  EXPECT_EQ(one.evaluations, halved.evaluations);
}

TEST(MultistartTest, SameStartsSameResult) {
  MultistartParams p;
  p.first_step = 0.5;
  const OptimizerResult a = run_multistart(sphere_problem, box, starts, p);
  const OptimizerResult b = run_multistart(sphere_problem, box, starts, p);
  EXPECT_EQ(a.best, b.best);
  EXPECT_EQ(a.evaluations, b.evaluations);
}

TEST(MultistartTest, ThreadCountDoesNotChangeTheResult) {
  // One thread; the machine's pool (0, and 3, more than this machine's cores); and 2 threads in a
  // pool of 4, which takes an arena of its own: the same runs, bit for bit.
  MultistartParams p;
  p.first_step = 0.5;
  p.threads = 1;
  const OptimizerResult one = run_multistart(sphere_problem, box, starts, p);
  const auto expect_same = [&](const OptimizerResult& many, const std::string& how) {
    EXPECT_EQ(many.best, one.best) << how;
    EXPECT_EQ(many.evaluations, one.evaluations) << how;
    ASSERT_EQ(many.history.size(), one.history.size()) << how;
    for (std::size_t i = 0; i < one.history.size(); ++i)
      EXPECT_EQ(many.history[i].best_objective, one.history[i].best_objective) << how;
  };
  for (unsigned threads : {0u, 3u}) {
    p.threads = threads;
    expect_same(run_multistart(sphere_problem, box, starts, p), std::to_string(threads) + " threads");
  }
  p.threads = 2;
  tbb::task_arena four(4);
  OptimizerResult in_four;
  four.execute([&] { in_four = run_multistart(sphere_problem, box, starts, p); });
  expect_same(in_four, "2 threads in a pool of 4");
}

TEST(MultistartTest, BadParametersNameTheField) {
  const auto expect_error = [](MultistartParams p, const std::string& field) {
    try {
      run_multistart(sphere_problem, box, starts, p);
      FAIL() << "no error for " << field;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  };
  MultistartParams p;
  p.first_evaluations = 5;
  expect_error(p, "optimizer.local_evaluations");
  p = {};
  p.growth = 0.5;
  expect_error(p, "optimizer.local_growth");
  p = {};
  p.polish_restarts = 0;
  expect_error(p, "optimizer.polish_restarts");
  p = {};
  p.polish_extension_gain = -1e-5;
  expect_error(p, "optimizer.polish_extension_gain");
  p = {};
  p.pattern_moves = -1;
  expect_error(p, "optimizer.pattern_moves");
  p = {};
  p.pattern_move_evaluations = 0;
  expect_error(p, "optimizer.pattern_move_evaluations");
  p = {};
  p.round_margins.reset();
  expect_error(p, "optimizer.round_margins");
  p = {};
  p.threads = 257;
  expect_error(p, "optimizer.threads");
  EXPECT_THROW(run_multistart(sphere_problem, box, {}, MultistartParams{}), Error);
}

}  // namespace
}  // namespace riskpath
