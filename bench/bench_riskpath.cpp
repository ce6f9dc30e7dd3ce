// Micro-benchmarks (Google Benchmark): curve evaluation, one fitness evaluation, one generation,
// and whole plans of the paper's scenario 1. Run: build/riskpath_bench [--benchmark_filter=...]
#include <benchmark/benchmark.h>

#include <random>

#include "riskpath/model/fitness.hpp"
#include "riskpath/plan/planner.hpp"
#include "riskpath/units.hpp"

namespace {

using namespace riskpath;

PlanningProblem scenario1() {
  PlanningProblem p;
  p.risks = {{{10, 0}, 1.0, 0.02}};
  p.vehicle.max_lateral_accel_mps2 = 4.0;  // 0.4 g with g = 10 (the paper's k_max 0.31)
  p.vehicle.curvature_model = CurvatureModel::paper;
  return p;
}

const AvoidanceParams near_optimum{0.7225, 2.0928, 7.3079, 9.4809, 2.7001};

void BM_CurvePoint(benchmark::State& state) {
  const AvoidancePath path({0, 10}, near_optimum);
  double u = 0.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(path.first().point(u));
    u = u > 0.999 ? 0.0 : u + 0.001;
  }
}
BENCHMARK(BM_CurvePoint);

void BM_CurveExactMaxCurvature(benchmark::State& state) {
  const AvoidancePath path({0, 10}, near_optimum);
  for (auto _ : state) benchmark::DoNotOptimize(path.max_abs_curvature());
}
BENCHMARK(BM_CurveExactMaxCurvature);

void BM_FitnessExactReport(benchmark::State& state) {
  const Fitness fitness(scenario1());
  for (auto _ : state) benchmark::DoNotOptimize(fitness.evaluate(near_optimum));
}
BENCHMARK(BM_FitnessExactReport);

// One optimiser-view evaluation: candidates within +-arg/1000 m of a good path (0: the path itself).
void BM_FitnessScore(benchmark::State& state) {
  const Fitness fitness(scenario1());
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> jitter(-state.range(0) / 1000.0, state.range(0) / 1000.0);
  std::vector<std::vector<double>> candidates(1024, Fitness::to_genes(near_optimum));
  for (auto& c : candidates)
    for (double& g : c) g += jitter(rng);
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(fitness.score(candidates[i++ % candidates.size()]));
}
BENCHMARK(BM_FitnessScore)->Arg(0)->Arg(20)->Arg(500);

// One generation of the paper's IGA (population 100): the run with one generation minus the
// initial population's evaluations is what a generation costs; reported per run.
void BM_IgaOneGeneration(benchmark::State& state) {
  const Fitness fitness(scenario1());
  const ScoreFunction score = [&fitness](const std::vector<double>& g) { return fitness.score(g); };
  IgaParams params;
  params.generations = static_cast<int>(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(run_iga(score, fitness.bounds(), params));
}
BENCHMARK(BM_IgaOneGeneration)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond);

// Whole plans of scenario 1: arg 0 the default planner, 1 the paper's IGA, 2 the default planner
// within a 90 deg/s steering-rate limit (bench/replan/paper-scenario-1-steer-rate.yaml).
void BM_Plan(benchmark::State& state) {
  PlanningProblem problem = scenario1();
  if (state.range(0) == 2) problem.vehicle.max_steer_rate_rad_s = to_rad(90.0);
  OptimizerSettings settings;
  settings.algorithm = state.range(0) == 1 ? Algorithm::iga : Algorithm::fast;
  std::uint64_t seed = 1;
  for (auto _ : state) {
    settings.iga.seed = seed++;
    benchmark::DoNotOptimize(plan(problem, settings));
  }
  state.SetLabel(to_string(settings.algorithm));
}
BENCHMARK(BM_Plan)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
