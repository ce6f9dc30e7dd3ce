// Optimiser comparison (issue #3): the pagmo problem, the pagmo baselines, the ref. [32] cubic
// baseline, the IGA budget mapping, the best-known value and `riskpath compare` itself.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <string>

#include <fmt/format.h>

#include "output_checks.hpp"
#include "riskpath/compare/baselines.hpp"
#include "riskpath/compare/compare.hpp"
#include "riskpath/compare/pagmo_problem.hpp"
#include "riskpath/error.hpp"
#include "riskpath/plan/cubic_baseline.hpp"

namespace riskpath {
namespace {

using nlohmann::json;

const Scenario& scenario_1() {
  static const Scenario s = load_scenario(std::filesystem::path(RISKPATH_SOURCE_DIR) / "examples/paper-scenario-1.yaml");
  return s;
}

std::vector<double> random_genes(const Bounds& b, std::mt19937_64& rng) {
  std::vector<double> g(b.dimension());
  for (std::size_t i = 0; i < g.size(); ++i) g[i] = std::uniform_real_distribution<double>(b.lower[i], b.upper[i])(rng);
  return g;
}

TEST(PagmoProblem, FitnessIsThePlannersOwnScore) {
  const PlanningProblem& problem = scenario_1().problem;
  const Fitness fitness(problem);
  const PagmoProblem penalty(problem, ConstraintHandling::penalty);
  const PagmoProblem declared(problem, ConstraintHandling::declared);
  EXPECT_EQ(penalty.get_nic(), 0u);
  EXPECT_EQ(declared.get_nic(), 1u);
  EXPECT_EQ(penalty.get_bounds().first, fitness.bounds().lower);
  EXPECT_EQ(penalty.get_bounds().second, fitness.bounds().upper);
  std::mt19937_64 rng(5);
  int feasible = 0;
  for (int i = 0; i < 3000; ++i) {
    const std::vector<double> g = random_genes(fitness.bounds(), rng);
    const Score s = fitness.score(g);
    const std::vector<double> f = penalty.fitness(g);
    const std::vector<double> c = declared.fitness(g);
    ASSERT_EQ(f.size(), 1u);
    ASSERT_EQ(c.size(), 2u);
    EXPECT_EQ(c[1], s.violation);
    if (s.feasible()) {
      ++feasible;
      EXPECT_EQ(f[0], s.objective);
      EXPECT_EQ(c[0], s.objective);
      EXPECT_LT(s.objective, penalty.penalty_offset());  // every infeasible point scores worse
    } else {
      EXPECT_EQ(f[0], penalty.penalty_offset() + penalty.penalty_weight() * s.violation);
      EXPECT_EQ(c[0], penalty.penalty_offset());
    }
  }
  EXPECT_GT(feasible, 0);
}

TEST(Baselines, EachStaysWithinTheBudgetAndReportsItsStatusHonestly) {
  const PlanningProblem& problem = scenario_1().problem;
  const Fitness fitness(problem);
  constexpr std::int64_t budget = 1500;
  for (const std::string& name : baseline_names()) {
    const BaselineRun run = run_baseline(name, problem, budget, 3);
    EXPECT_EQ(run.algorithm, name);
    EXPECT_LE(run.evaluations, budget) << name;
    EXPECT_GT(run.evaluations, budget / 2) << name;
    const Evaluation check = fitness.evaluate(run.params);
    EXPECT_EQ(run.feasible(), check.feasible()) << name;
    if (run.feasible()) {
      EXPECT_TRUE(std::isfinite(check.metrics.risk)) << name;
      EXPECT_EQ(check.metrics.risk, run.evaluation.metrics.risk) << name;
    }
    const BaselineRun again = run_baseline(name, problem, budget, 3);
    EXPECT_EQ(Fitness::to_genes(again.params), Fitness::to_genes(run.params)) << name << " not deterministic";
  }
  EXPECT_THROW(run_baseline("gaco", problem, 150, 1), Error);
  EXPECT_THROW(run_baseline("nonsense", problem, 1500, 1), Error);
}

TEST(IgaBudget, GenerationsFollowFromTheBudget) {
  OptimizerSettings paper;
  paper.algorithm = Algorithm::iga;
  EXPECT_EQ(default_budget(paper), 10100);  // 100 + 200 x 50
  EXPECT_EQ(settings_for_budget(paper, 10100).iga.generations, 200);
  EXPECT_EQ(settings_for_budget(paper, 10149).iga.generations, 200);
  EXPECT_THROW(settings_for_budget(paper, 149), Error);
  for (std::int64_t budget : {150, 777}) {
    const OptimizerSettings s = settings_for_budget(paper, budget);
    const PlanResult r = plan(scenario_1().problem, s);
    EXPECT_EQ(r.optimizer.evaluations, static_cast<std::int64_t>(iga_evaluation_count(s.iga)));
    EXPECT_LE(r.optimizer.evaluations, budget);
    EXPECT_GT(r.optimizer.evaluations, budget - 50);
  }
  // The default planner: 128 samples, 8 starts for 40 evaluations, then 4 x 60, 2 x 90, 1 x 135,
  // a 100-evaluation polish; under a budget the searches keep theirs and the samples get the rest.
  OptimizerSettings fast;
  fast.algorithm = Algorithm::fast;
  EXPECT_EQ(default_budget(fast), 128 + 8 * 40 + 4 * 60 + 2 * 90 + 135 + 100);
  for (std::int64_t budget : {1000, 5000}) {
    const OptimizerSettings s = settings_for_budget(fast, budget);
    EXPECT_EQ(s.fast.samples, budget - (default_budget(fast) - 128));
    EXPECT_FALSE(s.fast.last_round_both_sides);  // a search beside the last round's would pass the budget
    const PlanResult r = plan(scenario_1().problem, s);
    EXPECT_LE(r.optimizer.evaluations, budget);
    EXPECT_GE(r.optimizer.evaluations, s.fast.samples);  // COBYLA may stop early on its tolerance
  }
}

TEST(CubicBaseline, PiecesMeetWithContinuousTangents) {
  const PlanningProblem& problem = scenario_1().problem;
  std::mt19937_64 rng(11);
  for (int pieces : {2, 3, 5}) {
    const Bounds b = cubic_bounds(problem, pieces);
    ASSERT_EQ(b.dimension(), static_cast<std::size_t>(2 + 4 * (pieces - 1)));
    for (int trial = 0; trial < 20; ++trial) {
      const std::vector<double> g = random_genes(b, rng);
      const std::vector<BezierCurve> path = cubic_path(problem, g, pieces);
      ASSERT_EQ(path.size(), static_cast<std::size_t>(pieces));
      EXPECT_EQ(path.front().point(0.0).x, 0.0);
      EXPECT_EQ(path.front().point(0.0).y, 0.0);
      EXPECT_NEAR(path.back().point(1.0).x, 2.0 * problem.risks.front().position.x, 1e-12);
      EXPECT_NEAR(path.back().point(1.0).y, 0.0, 1e-12);
      EXPECT_NEAR(path.front().derivative(0.0).y, 0.0, 1e-12);  // leaves the global path tangentially
      EXPECT_NEAR(path.back().derivative(1.0).y, 0.0, 1e-12);
      for (std::size_t k = 0; k + 1 < path.size(); ++k) {
        const Vec2 end = path[k].point(1.0);
        const Vec2 start = path[k + 1].point(0.0);
        EXPECT_NEAR(distance(end, start), 0.0, 1e-12);
        const Vec2 t0 = path[k].derivative(1.0);
        const Vec2 t1 = path[k + 1].derivative(0.0);
        // G1 (here even C1): the same tangent on both sides of the junction.
        EXPECT_NEAR(cross(t0, t1), 0.0, 1e-9 * (1.0 + norm(t0) * norm(t1)));
        EXPECT_GE(dot(t0, t1), 0.0);
        EXPECT_NEAR(distance(t0, t1), 0.0, 1e-9 * (1.0 + norm(t0)));
      }
    }
  }
}

TEST(CubicBaseline, GaIsDeterministicPerSeedAndFindsACollisionFreePath) {
  const PlanningProblem& problem = scenario_1().problem;
  CubicGaParams p;
  p.population = 40;
  p.generations = 30;
  p.seed = 4;
  const CubicGaResult a = run_cubic_ga(problem, p);
  const CubicGaResult b = run_cubic_ga(problem, p);
  EXPECT_EQ(a.genes, b.genes);
  EXPECT_EQ(a.evaluations, cubic_ga_evaluations(p));
  EXPECT_TRUE(a.metrics.collision_free);
  EXPECT_GT(a.metrics.min_distance_m, problem.vehicle.radius_m);
  EXPECT_GT(a.metrics.length_m, 2.0 * problem.risks.front().position.x);
  p.seed = 5;
  EXPECT_NE(run_cubic_ga(problem, p).genes, a.genes);
  p.elite = p.population - 1;
  EXPECT_THROW(run_cubic_ga(problem, p), Error);
}

TEST(BestKnown, IsFeasibleAndBeatsThePublishedPath) {
  const BestKnown b = best_known(scenario_1().problem, 300, 2);
  EXPECT_TRUE(b.evaluation.feasible());
  EXPECT_EQ(b.risk, b.evaluation.metrics.risk);
  EXPECT_LT(b.risk, 21.6041);  // the published path, edge distance (docs/model.md §7)
  EXPECT_GE(b.evaluations, 100 * 300);
  EXPECT_NE(b.method.find("COBYLA"), std::string::npos);
}

/// The comparison JSON without wall times, which are the only thing allowed to vary.
json without_times(json j) {
  for (json& a : j.at("algorithms")) {
    a.at("summary").erase("median_time_ms");
    for (json& r : a.at("runs")) r.erase("time_ms");
  }
  return j;
}

TEST(Compare, OutputDoesNotDependOnTheThreadCount) {
  CompareSettings s;
  s.algorithms = {"iga", "ref32", "pso", "simulated_annealing", "ihs"};
  s.runs = 3;
  s.evaluations = 400;
  s.best_known_risk = 19.6611;
  s.threads = 1;
  const Comparison one = run_comparison(scenario_1(), s);
  s.threads = 2;
  const Comparison two = run_comparison(scenario_1(), s);
  const json a = without_times(comparison_to_json(scenario_1(), one));
  const json b = without_times(comparison_to_json(scenario_1(), two));
  EXPECT_EQ(a, b);
  EXPECT_EQ(comparison_markdown(one).substr(0, 200), comparison_markdown(two).substr(0, 200));

  EXPECT_EQ(a.at("budget_evaluations"), 400);
  EXPECT_EQ(a.at("runs"), 3);
  EXPECT_EQ(a.at("best_known").at("risk"), 19.6611);
  for (const char* key : {"scenario", "risk", "limits", "frame"}) EXPECT_TRUE(a.contains(key)) << key;
  ASSERT_EQ(a.at("algorithms").size(), 5u);
  for (const json& alg : a.at("algorithms")) {
    ASSERT_EQ(alg.at("runs").size(), 3u);
    for (const char* key : {"best", "median", "worst", "feasible_share", "median_length_m", "peak_curvature",
                            "peak_heading_deg", "median_evaluations", "median_gap_percent"}) {
      EXPECT_TRUE(alg.at("summary").contains(key)) << key;
    }
    for (const json& r : alg.at("runs")) {
      EXPECT_LE(r.at("evaluations").get<std::int64_t>(), 400);
      EXPECT_EQ(r.at("risk").is_null(), !r.at("feasible").get<bool>());
    }
    if (alg.at("summary").at("feasible_share").get<double>() > 0) {
      const json& path = alg.at("median_path");
      ASSERT_GT(path.size(), 50u);
      EXPECT_EQ(path.front(), json::array({0.0, 0.0}));
      EXPECT_NEAR(path.back()[0].get<double>(), 20.0, 1e-9);
    }
  }
  EXPECT_EQ(a.at("algorithms")[0].at("name"), "iga");
  EXPECT_EQ(a.at("algorithms")[0].at("runs")[0].at("seed"), 1);
}

TEST(Compare, RejectsUnknownOrRepeatedAlgorithms) {
  CompareSettings s;
  s.runs = 1;
  s.evaluations = 400;
  s.best_known_risk = 1.0;
  s.algorithms = {"iga", "bogus"};
  EXPECT_THROW(run_comparison(scenario_1(), s), Error);
  s.algorithms = {"pso", "pso"};
  EXPECT_THROW(run_comparison(scenario_1(), s), Error);
}

TEST(CompareCli, WritesJsonAndMarkdown) {
  const std::filesystem::path dir = testing::fresh_temp_dir("compare-cli");
  const std::string command = fmt::format(
      "'{}' compare '{}/examples/paper-scenario-2.yaml' --algorithms iga,de --runs 2 --evaluations 300 "
      "--best-known 14.5 --threads 2 --out '{}' --markdown '{}' -q 2>'{}'",
      RISKPATH_CLI, RISKPATH_SOURCE_DIR, (dir / "c.json").string(), (dir / "c.md").string(),
      (dir / "err").string());
  const int status = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << testing::read_text(dir / "err");
  EXPECT_EQ(testing::read_text(dir / "err"), "");
  const json j = json::parse(testing::read_text(dir / "c.json"));
  EXPECT_EQ(j.at("scenario"), "paper-scenario-2.yaml");
  EXPECT_EQ(j.at("algorithms").size(), 2u);
  const std::string md = testing::read_text(dir / "c.md");
  EXPECT_NE(md.find("| iga |"), std::string::npos) << md;
  EXPECT_NE(md.find("| de |"), std::string::npos) << md;

  const std::string bad = fmt::format("'{}' compare '{}/examples/paper-scenario-2.yaml' --algorithms nope -q 2>'{}'",
                                      RISKPATH_CLI, RISKPATH_SOURCE_DIR, (dir / "err").string());
  const int bad_status = std::system(bad.c_str());
  EXPECT_EQ(WEXITSTATUS(bad_status), 1);
  EXPECT_NE(testing::read_text(dir / "err").find("unknown algorithm \"nope\""), std::string::npos);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace riskpath
