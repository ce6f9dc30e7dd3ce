// riskpath bench: time distribution per plan for the default planner and the paper's IGA, their
// evaluations and gap to the best-known value, and the best pagmo optimiser's time to the same gap.

#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include <fmt/format.h>

#include "bench_stats.hpp"
#include "bench_suite.hpp"
#include "cli.hpp"
#include "outputs.hpp"
#include "riskpath/compare/baselines.hpp"
#include "riskpath/compare/best_known.hpp"
#include "riskpath/error.hpp"
#include "riskpath/io/result_io.hpp"

namespace riskpath::cli {
namespace {

using nlohmann::json;

struct BenchArgs {
  std::string scenario;
  int runs = 30;
  int pagmo_runs = 5;
  std::string out;
  bool quiet = false;
};

/// One planner's runs over seeds 1..runs.
json bench_planner(const Scenario& scenario, Algorithm algorithm, int runs, double best) {
  OptimizerSettings settings = scenario.optimizer;
  settings.algorithm = algorithm;
  settings.time_budget_ms = 0.0;
  std::vector<double> times, gaps, evaluations;
  int feasible = 0;
  for (int seed = 1; seed <= runs; ++seed) {
    settings.iga.seed = static_cast<std::uint64_t>(seed);
    const PlanResult r = plan(scenario.problem, settings);
    times.push_back(r.runtime_ms);
    evaluations.push_back(static_cast<double>(r.optimizer.evaluations));
    if (r.status == PlanStatus::planned) {
      ++feasible;
      gaps.push_back(gap_percent(r.evaluation.metrics.risk, best));
    }
  }
  return {{"algorithm", to_string(algorithm)},
          {"runs", runs},
          {"feasible_runs", feasible},
          {"time_ms", {{"min", percentile(times, 0)}, {"median", percentile(times, 0.5)},
                       {"p95", percentile(times, 0.95)}, {"max", percentile(times, 1)}}},
          {"median_evaluations", percentile(evaluations, 0.5)},
          {"median_gap_percent", gaps.empty() ? json(nullptr) : json(percentile(gaps, 0.5))},
          {"worst_gap_percent", gaps.empty() ? json(nullptr) : json(percentile(gaps, 1))}};
}

/// For each pagmo baseline, the smallest budget (doubling from 1000) at which the median gap of
/// `runs` seeds reaches `target` percent, and the median wall time then.
json bench_pagmo(const Scenario& scenario, int runs, double best, double target, bool quiet) {
  json rows = json::array();
  for (const std::string& name : baseline_names()) {
    json row = {{"algorithm", name}, {"reached", false}};
    for (std::int64_t budget = 1000; budget <= 512000; budget *= 2) {
      std::vector<double> gaps, times;
      try {
        for (int seed = 1; seed <= runs; ++seed) {
          const BaselineRun r = run_baseline(name, scenario.problem, budget, static_cast<std::uint64_t>(seed));
          times.push_back(r.time_ms);
          gaps.push_back(r.feasible() ? gap_percent(r.evaluation.metrics.risk, best) : INFINITY);
        }
      } catch (const Error&) {
        continue;  // a budget below one generation of this algorithm
      }
      const double gap = percentile(gaps, 0.5);
      row["budget"] = budget;
      row["median_gap_percent"] = std::isfinite(gap) ? json(gap) : json(nullptr);
      row["median_time_ms"] = percentile(times, 0.5);
      if (gap <= target) {
        row["reached"] = true;
        break;
      }
    }
    log(quiet, "  " + pagmo_progress(row, target));
    rows.push_back(row);
  }
  return rows;
}

int run_bench(const BenchArgs& args) {
  require_greater("--runs", args.runs, 0.0);
  require_greater("--pagmo-runs", args.pagmo_runs, 0.0);
  Outputs outputs({args.scenario}, args.quiet);
  outputs.claim("the table", "-");
  outputs.claim("--out", args.out);
  const Scenario scenario = load_scenario(args.scenario);
  const unsigned threads = std::max(1u, std::thread::hardware_concurrency());
  log(args.quiet, fmt::format("{}: best-known value (long runs + COBYLA) ...", args.scenario));
  const BestKnown best = best_known(scenario.problem, 10100, threads);
  log(args.quiet, fmt::format("  best known {:.6f}: {}", best.risk, best.method));

  json planners = json::array();
  for (Algorithm a : {Algorithm::fast, Algorithm::iga}) {
    planners.push_back(bench_planner(scenario, a, args.runs, best.risk));
    log(args.quiet, "  " + planner_progress(planners.back()));
  }
  const json& fast = planners.front();
  const double target = fast["median_gap_percent"].is_number() ? fast["median_gap_percent"].get<double>() : 0.0;
  const json pagmo = bench_pagmo(scenario, args.pagmo_runs, best.risk, target, args.quiet);
  json fastest = nullptr;
  for (const json& row : pagmo)
    if (row["reached"] && (fastest.is_null() || row["median_time_ms"] < fastest["median_time_ms"])) fastest = row;
  const double fast_ms = fast["time_ms"]["median"];
  json result = {{"scenario", args.scenario},
                 {"best_known", {{"risk", best.risk}, {"method", best.method}}},
                 {"planners", planners},
                 {"pagmo", pagmo},
                 {"fastest_pagmo_to_same_gap", fastest},
                 {"pagmo_time_ratio", fastest.is_null() ? json(nullptr) : json(fastest["median_time_ms"].get<double>() / fast_ms)}};

  std::string table = fmt::format("{}: best known {:.6f}\n", args.scenario, best.risk);
  table += "| planner | feasible | time min / median / p95 / max (ms) | median evaluations | median gap | worst gap |\n";
  table += "|---|---|---|---|---|---|\n";
  for (const json& p : planners) {
    const json& t = p["time_ms"];
    table += fmt::format("| {} | {}/{} | {:.3f} / {:.3f} / {:.3f} / {:.3f} | {:.0f} | {} | {} |\n",
                         p["algorithm"].get<std::string>(), p["feasible_runs"].get<int>(), p["runs"].get<int>(),
                         t["min"].get<double>(), t["median"].get<double>(), t["p95"].get<double>(), t["max"].get<double>(),
                         p["median_evaluations"].get<double>(),
                         p["median_gap_percent"].is_null() ? "-" : fmt::format("{:.3f}%", p["median_gap_percent"].get<double>()),
                         p["worst_gap_percent"].is_null() ? "-" : fmt::format("{:.3f}%", p["worst_gap_percent"].get<double>()));
  }
  table += fastest.is_null()
               ? fmt::format("no pagmo optimiser reached the default planner's median gap ({:.3f}%) within 512000 evaluations\n", target)
               : fmt::format("fastest pagmo optimiser to the same median gap ({:.3f}%): {} with {} evaluations, {:.1f} ms = {:.2f}x the default planner's median\n",
                             target, fastest["algorithm"].get<std::string>(), fastest["budget"].get<std::int64_t>(),
                             fastest["median_time_ms"].get<double>(), result["pagmo_time_ratio"].get<double>());
  if (outputs.has("--out")) outputs.stage("--out", result.dump(2) + "\n");
  outputs.stage("the table", table);
  outputs.commit();
  return exit_ok;
}

}  // namespace

Command add_bench(CLI::App& app) {
  auto args = std::make_shared<BenchArgs>();
  auto suite = std::make_shared<SuiteArgs>();
  CLI::App* command = app.add_subcommand(
      "bench", "Time the planners and compare with pagmo at the same gap; or, with --suite DIR, the scenario suite "
               "against its best-known values and CMA-ES (docs/suite.md)");
  CLI::Option* scenario = command->add_option("scenario", args->scenario, "Scenario file (YAML or JSON)");
  CLI::Option* dir = command->add_option("--suite", suite->dir, "Benchmark every *.yaml of this suite directory instead")
      ->check(file_name());
  scenario->excludes(dir);
  command->add_option("--runs", args->runs, "Seeds per planner, <= 1000")->capture_default_str()->check(CLI::Range(1, 1000));
  command->add_option("--pagmo-runs", args->pagmo_runs, "Seeds per pagmo optimiser and budget, <= 100")
      ->capture_default_str()
      ->check(CLI::Range(1, 100));
  command->add_option("--seeds", suite->seeds, "--suite: seeds 1..N per scenario and solver, <= 100")
      ->capture_default_str()
      ->check(CLI::Range(1, 100));
  command->add_option("--threads", suite->threads, "--suite: scenarios side by side (1 keeps times clean), <= 256")
      ->capture_default_str()
      ->check(CLI::Range(1, 256));
  command->add_option("--best-known", suite->best_known, "--suite: best-known file (default DIR/best_known.json)")
      ->check(file_name());
  command->add_flag("--refresh-best-known", suite->refresh, "--suite: compute the best-known file instead");
  command->add_flag("--long-runs", suite->long_runs,
                    "--refresh-best-known: also best_known()'s long runs where an entry exists (always where none does)");
  command->add_option("--refresh-seeds", suite->refresh_seeds,
                      "--refresh-best-known: default-planner seeds with a large budget, <= 1000")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000));
  command->add_option("--out", args->out, "Write the figures as JSON to this file")
      ->check(file_name());
  command->add_flag("-q,--quiet", args->quiet, "No progress on stderr");
  return {command, [args, suite, dir] {
            if (dir->count() == 0) {
              if (args->scenario.empty()) throw Error("bench: give a SCENARIO file or --suite DIR");
              return run_bench(*args);
            }
            suite->out = args->out;
            suite->quiet = args->quiet;
            return is_chain_suite(suite->dir) ? run_bench_chain_suite(*suite) : run_bench_suite(*suite);
          }};
}

}  // namespace riskpath::cli
