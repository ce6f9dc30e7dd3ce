// riskpath bench --suite DIR [--refresh-best-known]: the scenario suite of docs/suite.md.

#include "bench_suite.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <mutex>
#include <sstream>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "bench_stats.hpp"
#include "cli.hpp"
#include "outputs.hpp"
#include "detail/parallel.hpp"
#include "riskpath/compare/baselines.hpp"
#include "riskpath/compare/best_known.hpp"
#include "riskpath/plan/exact_refine.hpp"
#include "riskpath/error.hpp"
#include "riskpath/io/result_io.hpp"
#include "riskpath/io/scenario.hpp"
#include "riskpath/model/infeasibility.hpp"

namespace riskpath::cli {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr double inf = std::numeric_limits<double>::infinity();
constexpr std::int64_t best_known_budget = 10100;  // best_known(): 4 runs of 25 x this
constexpr int refine_evaluations = 3000;           // COBYLA on the best planner run (exact report)
constexpr std::int64_t cmaes_min_budget = 40;      // pagmo cmaes: population 20 + one generation
constexpr std::int64_t cmaes_max_budget = 10'000'000;
constexpr double below_best_share = 1e-9;          // a risk this far below best known is a new best
constexpr int worst_listed = 10;
constexpr int equal_time_attempts = 4;             // CMA-ES runs to match one planner run's wall time

std::string best_known_file(const SuiteArgs& args) {
  return args.best_known.empty() ? (fs::path(args.dir) / "best_known.json").string() : args.best_known;
}

AvoidanceParams params_of(const json& j) {
  return {j.at("x1").get<double>(), j.at("x2").get<double>(), j.at("x3").get<double>(), j.at("x4").get<double>(),
          j.at("h").get<double>()};
}

json read_json(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw Error(fmt::format("{}: cannot read (run riskpath bench --suite DIR --refresh-best-known)", file));
  try {
    return json::parse(in);
  } catch (const json::exception& e) {
    throw Error(fmt::format("{}: not valid JSON ({})", file, e.what()));
  }
}

// ---- best known ------------------------------------------------------------------------------

/// One scenario's best-known entry: the least risk over best_known(), the default planner over
/// many seeds with a large budget (its best refined by COBYLA), and the previous entry if its
/// curve still passes the exact report.
/// The default planner with a large budget, for best-known values: 32x the samples, 4x the starts,
/// 5x the first round's evaluations and 20x the polish.
FastParams large_planner() {
  FastParams p;
  p.samples = 4096;
  p.starts = 32;
  p.local.first_evaluations = 200;
  p.local.polish_evaluations = 2000;
  return p;
}
constexpr const char* large_planner_text = "4096 samples, 32 starts of 200 evaluations, polish 2000";

json refresh_one(const fs::path& file, const SuiteArgs& args, const json& previous, double& seconds) {
  const auto start = std::chrono::steady_clock::now();
  const Scenario scenario = load_scenario(file);
  const PlanningProblem& problem = scenario.problem;
  const Fitness fitness(problem);
  const std::optional<std::string> proof = infeasibility_argument(problem);

  double best = inf;
  AvoidanceParams best_params;
  std::string method;
  std::int64_t evaluations = 0;
  const auto offer = [&](double risk, const AvoidanceParams& p, const std::string& how) {
    if (risk < best) best = risk, best_params = p, method = how;
  };

  const bool have_entry = previous.is_object() && previous.contains("feasible");
  if (args.long_runs || !have_entry) {
    const BestKnown long_runs = best_known(problem, best_known_budget, 1);
    evaluations += long_runs.evaluations;
    if (long_runs.evaluation.feasible() && std::isfinite(long_runs.risk)) {
      const auto at = long_runs.method.rfind("best: ");
      offer(long_runs.risk, long_runs.params,
            "best_known(): " + (at == std::string::npos ? long_runs.method : long_runs.method.substr(at + 6)));
    }
  }

  OptimizerSettings settings = scenario.optimizer;
  settings.algorithm = Algorithm::fast;
  settings.time_budget_ms = 0.0;
  settings.fast = large_planner();
  double planner_best = inf;
  AvoidanceParams planner_params;
  int planner_seed = 0;
  for (int seed = 1; seed <= args.refresh_seeds; ++seed) {
    settings.iga.seed = static_cast<std::uint64_t>(seed);
    const PlanResult r = plan(problem, settings);
    evaluations += r.optimizer.evaluations;
    if (r.status == PlanStatus::planned && r.evaluation.metrics.risk < planner_best)
      planner_best = r.evaluation.metrics.risk, planner_params = r.params, planner_seed = seed;
  }
  if (planner_seed > 0) {
    const AvoidanceParams refined = refine_exact(fitness, planner_params, refine_evaluations, evaluations);
    const Evaluation e = fitness.evaluate(refined);
    offer(planner_best, planner_params, fmt::format("fast seed {} ({})", planner_seed, large_planner_text));
    if (e.feasible()) offer(e.metrics.risk, refined, fmt::format("fast seed {} ({}) + COBYLA", planner_seed, large_planner_text));
  }
  if (previous.is_object() && previous.value("feasible", false) && previous.contains("params")) {
    const AvoidanceParams p = params_of(previous["params"]);
    const Evaluation e = fitness.evaluate(p);
    if (e.feasible()) offer(e.metrics.risk, p, previous.value("method", std::string("previous best known")));
  }

  const bool feasible = std::isfinite(best);
  if (feasible && proof)
    throw Error(fmt::format("{}: a feasible path (risk {}) contradicts the infeasibility argument: {}", file.string(), best, *proof));
  seconds = ms_since(start) / 1000.0;
  json entry = {{"feasible", feasible},
                {"risk", feasible ? json(best) : json(nullptr)},
                {"params", feasible ? params_json(best_params) : json(nullptr)},
                {"method", feasible ? method : std::string("no feasible curve found")},
                {"evaluations", evaluations},
                {"seconds", std::round(seconds * 100.0) / 100.0}};
  if (!feasible) entry["argument"] = proof ? *proof : std::string("none found by any optimiser");
  return entry;
}

int refresh_best_known(const SuiteArgs& args) {
  if (!args.out.empty()) throw Error("--out: --refresh-best-known writes the best-known file (--best-known, default DIR/best_known.json)");
  const std::vector<fs::path> files = suite_files(args.dir);
  const std::string out = best_known_file(args);
  // The best-known file is read, then written: the one output that may name an input.
  Outputs outputs(std::vector<fs::path>(files.begin(), files.end()), args.quiet);
  outputs.claim("the summary", "-");
  outputs.claim("--best-known", out);
  json previous = json::object();
  if (fs::exists(out)) previous = read_json(out).value("scenarios", json::object());
  std::vector<json> entries(files.size());
  std::vector<double> seconds(files.size(), 0.0);
  std::mutex mutex;
  std::size_t done = 0;
  const auto start = std::chrono::steady_clock::now();
  detail::parallel_for(files.size(), std::max(1u, args.threads), [&](std::size_t i) {
    const std::string name = files[i].filename().string();
    entries[i] = refresh_one(files[i], args, previous.value(name, json(nullptr)), seconds[i]);
    const std::lock_guard<std::mutex> lock(mutex);
    ++done;
    const json& e = entries[i];
    log(args.quiet, fmt::format("[{}/{}] {}: {} ({:.1f} s)", done, files.size(), name,
                                e["feasible"].get<bool>() ? fmt::format("best known {:.9g} by {}", e["risk"].get<double>(),
                                                                        e["method"].get<std::string>())
                                                          : "infeasible, " + e["argument"].get<std::string>(),
                                seconds[i]));
  });
  json scenarios = json::object();
  for (std::size_t i = 0; i < files.size(); ++i) scenarios[files[i].filename().string()] = entries[i];
  const json result = {
      {"generated_by", fmt::format("riskpath bench --suite {} --refresh-best-known --refresh-seeds {}", args.dir, args.refresh_seeds)},
      {"method",
       fmt::format("per scenario the least risk that passes Fitness::evaluate over: best_known() with budget {} (4 long runs "
                   "of {} evaluations: iga seeds 1 and 2, pagmo sade and cmaes seed 1, each refined by COBYLA; run where "
                   "the file had no entry, or with --long-runs); the default planner with {} over seeds 1..{}, its "
                   "best refined by COBYLA ({} evaluations); and the previous entry of this file if its curve still "
                   "passes (so the file only improves). Infeasible: no run found a feasible curve; `argument` is a "
                   "proof where one exists.",
                   best_known_budget, 25 * best_known_budget, large_planner_text, args.refresh_seeds,
                   refine_evaluations)},
      {"scenarios", scenarios}};
  outputs.stage("--best-known", result.dump(1) + "\n");
  int feasible = 0, proven = 0;
  for (const json& e : entries) {
    if (e["feasible"].get<bool>()) ++feasible;
    else if (e["argument"].get<std::string>().rfind("proven", 0) == 0) ++proven;
  }
  outputs.stage("the summary", fmt::format("{}: {} scenarios, {} feasible, {} infeasible ({} proven); {:.0f} s on {} thread(s)\n",
                                           out, files.size(), feasible, files.size() - feasible, proven,
                                           ms_since(start) / 1000.0, std::max(1u, args.threads)));
  outputs.commit();
  return exit_ok;
}

// ---- bench -----------------------------------------------------------------------------------

struct Run {
  bool planned = false;
  double risk = nan;
  double time_ms = 0.0;
  std::int64_t evaluations = 0;
};

constexpr int solver_count = 3;
const char* const solver_names[solver_count] = {"fast (default)", "cmaes, equal evaluations", "cmaes, equal wall time"};
const char* const solver_keys[solver_count] = {"fast", "cmaes_equal_evaluations", "cmaes_equal_time"};

struct ScenarioRuns {
  std::string name;
  bool feasible = false;  ///< per best known
  bool proven = false;    ///< infeasible with a proof
  double best = nan;
  std::vector<Run> runs[solver_count];
  double cmaes_ms_per_evaluation = 0.0;
};

Run cmaes_run(const PlanningProblem& problem, std::int64_t budget, std::uint64_t seed) {
  const BaselineRun r = run_baseline("cmaes", problem, std::clamp(budget, cmaes_min_budget, cmaes_max_budget), seed);
  return {r.feasible(), r.feasible() ? r.evaluation.metrics.risk : nan, r.time_ms, r.evaluations};
}

ScenarioRuns bench_one(const fs::path& file, const json& known, int seeds) {
  const Scenario scenario = load_scenario(file);
  ScenarioRuns s;
  s.name = file.filename().string();
  s.feasible = known.at("feasible").get<bool>();
  s.best = s.feasible ? known.at("risk").get<double>() : nan;
  s.proven = !s.feasible && known.value("argument", std::string()).rfind("proven", 0) == 0;
  OptimizerSettings settings = scenario.optimizer;
  settings.time_budget_ms = 0.0;
  std::vector<double> ms_per_evaluation;
  for (int seed = 1; seed <= seeds; ++seed) {
    settings.iga.seed = static_cast<std::uint64_t>(seed);
    const PlanResult r = plan(scenario.problem, settings);
    const bool planned = r.status == PlanStatus::planned;
    s.runs[0].push_back({planned, planned ? r.evaluation.metrics.risk : nan, r.runtime_ms, r.optimizer.evaluations});
    s.runs[1].push_back(cmaes_run(scenario.problem, r.optimizer.evaluations, static_cast<std::uint64_t>(seed)));
    ms_per_evaluation.push_back(s.runs[1].back().time_ms / static_cast<double>(s.runs[1].back().evaluations));
  }
  // Equal wall time: CMA-ES's cost per evaluation on this scenario (median over the equal-evaluation
  // runs, setup included) turns each planner run's wall time into a first budget; the budget is
  // rescaled by the measured time, up to 3 times, until the run takes 0.8-1.25x the planner's.
  s.cmaes_ms_per_evaluation = percentile(ms_per_evaluation, 0.5);
  for (int seed = 1; seed <= seeds; ++seed) {
    const double target_ms = s.runs[0][static_cast<std::size_t>(seed - 1)].time_ms;
    double budget = target_ms / s.cmaes_ms_per_evaluation;
    Run r;
    for (int attempt = 0; attempt < equal_time_attempts; ++attempt) {
      r = cmaes_run(scenario.problem, std::llround(budget), static_cast<std::uint64_t>(seed));
      const double ratio = r.time_ms / target_ms;
      if ((ratio >= 0.8 && ratio <= 1.25) || (ratio > 1.0 && r.evaluations <= cmaes_min_budget)) break;
      budget = static_cast<double>(r.evaluations) / ratio;
    }
    s.runs[2].push_back(r);
  }
  return s;
}

double run_gap(const ScenarioRuns& s, const Run& r) { return r.planned ? gap_percent(r.risk, s.best) : inf; }

std::string percent(double v) {
  if (std::isinf(v)) return "inf";
  return std::abs(v) < 0.01 && v != 0.0 ? fmt::format("{:.2e}%", v) : fmt::format("{:.3f}%", v);
}

std::string quantiles(const std::vector<double>& v, std::initializer_list<double> qs, bool as_percent) {
  if (v.empty()) return "-";
  std::string out;
  for (double q : qs) {
    if (!out.empty()) out += " / ";
    const double x = percentile(v, q);
    out += as_percent ? percent(x) : fmt::format("{:.3g}", x);
  }
  return out;
}

json quantile_json(const std::vector<double>& v, std::initializer_list<std::pair<const char*, double>> qs) {
  json out = json::object();
  for (const auto& [key, q] : qs) {
    if (v.empty()) out[key] = nullptr;
    else {
      const double x = percentile(v, q);
      out[key] = std::isinf(x) ? json("inf") : json(x);
    }
  }
  return out;
}

struct Summary {
  int runs = 0, feasible_runs = 0, false_infeasible = 0, infeasible_runs = 0, called_infeasible = 0,
      found_on_infeasible = 0, below_best = 0;
  std::vector<double> gaps, times, plan_times, verdict_times, evaluations;  // plan_times: on feasible scenarios
};

Summary summarise(const std::vector<ScenarioRuns>& all, int solver) {
  Summary m;
  for (const ScenarioRuns& s : all) {
    for (const Run& r : s.runs[solver]) {
      ++m.runs;
      m.times.push_back(r.time_ms);
      m.evaluations.push_back(static_cast<double>(r.evaluations));
      if (s.feasible) {
        ++m.feasible_runs;
        m.plan_times.push_back(r.time_ms);
        if (!r.planned) ++m.false_infeasible;
        m.gaps.push_back(run_gap(s, r));
        if (r.planned && r.risk < s.best * (1.0 - below_best_share)) ++m.below_best;
      } else {
        ++m.infeasible_runs;
        if (r.planned) ++m.found_on_infeasible;
        else ++m.called_infeasible, m.verdict_times.push_back(r.time_ms);
      }
    }
  }
  return m;
}

json summary_json(const Summary& m) {
  return {{"runs", m.runs},
          {"runs_on_feasible_scenarios", m.feasible_runs},
          {"false_infeasible", m.false_infeasible},
          {"runs_below_best_known", m.below_best},
          {"gap_percent", quantile_json(m.gaps, {{"median", 0.5}, {"p90", 0.9}, {"p99", 0.99}, {"max", 1.0}})},
          {"time_ms", quantile_json(m.times, {{"median", 0.5}, {"p99", 0.99}, {"max", 1.0}})},
          {"time_ms_on_feasible_scenarios", quantile_json(m.plan_times, {{"median", 0.5}, {"p99", 0.99}, {"max", 1.0}})},
          {"evaluations", quantile_json(m.evaluations, {{"median", 0.5}, {"max", 1.0}})},
          {"runs_on_infeasible_scenarios", m.infeasible_runs},
          {"called_infeasible", m.called_infeasible},
          {"found_a_path_on_infeasible", m.found_on_infeasible},
          {"verdict_time_ms", quantile_json(m.verdict_times, {{"median", 0.5}, {"max", 1.0}})}};
}

json runs_json(const ScenarioRuns& s) {
  json out = {{"feasible", s.feasible}, {"best_known", s.feasible ? json(s.best) : json(nullptr)},
              {"cmaes_ms_per_evaluation", s.cmaes_ms_per_evaluation}};
  for (int k = 0; k < solver_count; ++k) {
    json runs = json::array();
    for (const Run& r : s.runs[k])
      runs.push_back({{"planned", r.planned}, {"risk", number_or_null(r.risk)}, {"time_ms", r.time_ms},
                      {"evaluations", r.evaluations},
                      {"gap_percent", s.feasible && r.planned ? json(run_gap(s, r)) : json(nullptr)}});
    out[solver_keys[k]] = runs;
  }
  return out;
}

std::string progress_line(const ScenarioRuns& s, std::size_t done, std::size_t total) {
  std::string line = fmt::format("[{}/{}] {}:", done, total, s.name);
  for (int k = 0; k < solver_count; ++k) {
    int planned = 0;
    std::vector<double> gaps, times;
    for (const Run& r : s.runs[k]) {
      planned += r.planned;
      times.push_back(r.time_ms);
      if (s.feasible) gaps.push_back(run_gap(s, r));
    }
    line += fmt::format("{} {} {}/{} planned", k ? ";" : "", solver_keys[k], planned, s.runs[k].size());
    if (s.feasible) line += ", worst gap " + percent(percentile(gaps, 1.0));
    line += fmt::format(", median {:.3g} ms", percentile(times, 0.5));
  }
  return line + (s.feasible ? "" : s.proven ? " (proven infeasible)" : " (infeasible per best known)");
}

std::string summary_table(const SuiteArgs& args, const std::vector<ScenarioRuns>& all, const Summary* m) {
  int feasible = 0, proven = 0;
  for (const ScenarioRuns& s : all) feasible += s.feasible, proven += s.proven;
  const int infeasible = static_cast<int>(all.size()) - feasible;
  std::string t = fmt::format(
      "Suite {}: {} scenarios ({} feasible per best known, {} infeasible of which {} proven), seeds 1..{}, "
      "{} thread(s).\nWall times on a shared 2-core VM: expect noise of tens of percent (docs/performance.md). "
      "Gaps to best known; a run that finds no path on a feasible scenario (false infeasible) counts as an "
      "infinite gap.\n\n",
      args.dir, all.size(), feasible, infeasible, proven, args.seeds, std::max(1u, args.threads));
  t += "| solver | runs | on feasible | false infeasible | gap median / p90 / p99 / max | time median / p99 / max, ms "
       "| the same on feasible scenarios | evaluations median |\n";
  t += "|---|---|---|---|---|---|---|---|\n";
  for (int k = 0; k < solver_count; ++k) {
    t += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {:.0f} |\n", solver_names[k], m[k].runs, m[k].feasible_runs,
                     m[k].false_infeasible, quantiles(m[k].gaps, {0.5, 0.9, 0.99, 1.0}, true),
                     quantiles(m[k].times, {0.5, 0.99, 1.0}, false), quantiles(m[k].plan_times, {0.5, 0.99, 1.0}, false),
                     percentile(m[k].evaluations, 0.5));
  }
  t += fmt::format("\nInfeasible scenarios ({}, {} runs each solver):\n\n", infeasible, m[0].infeasible_runs);
  t += "| solver | said infeasible | found a path (best known must be refreshed) | verdict time median / max, ms |\n|---|---|---|---|\n";
  for (int k = 0; k < solver_count; ++k) {
    t += fmt::format("| {} | {}/{} | {} | {} |\n", solver_names[k], m[k].called_infeasible, m[k].infeasible_runs,
                     m[k].found_on_infeasible, quantiles(m[k].verdict_times, {0.5, 1.0}, false));
  }
  t += "\n(Verdict target for the default planner: <= 50 ms.)\n";
  for (int k = 0; k < solver_count; ++k)
    if (m[k].below_best) t += fmt::format("{}: {} runs below best known (refresh best_known.json)\n", solver_names[k], m[k].below_best);

  // Worst first: by worst gap (infinite where a seed found no path), then by false-infeasible seeds,
  // then by median gap.
  struct Rank {
    double worst_gap, median_gap;
    int missed;
    const ScenarioRuns* s;
  };
  std::vector<Rank> worst;
  int with_missed = 0;
  for (const ScenarioRuns& s : all) {
    if (!s.feasible) continue;
    std::vector<double> gaps;
    int missed = 0;
    for (const Run& r : s.runs[0]) gaps.push_back(run_gap(s, r)), missed += !r.planned;
    with_missed += missed > 0;
    worst.push_back({percentile(gaps, 1.0), percentile(gaps, 0.5), missed, &s});
  }
  std::stable_sort(worst.begin(), worst.end(), [](const Rank& a, const Rank& b) {
    if (a.worst_gap != b.worst_gap) return a.worst_gap > b.worst_gap;
    if (a.missed != b.missed) return a.missed > b.missed;
    return a.median_gap > b.median_gap;
  });
  t += fmt::format("\nScenarios where the default planner missed a path on at least one seed: {} of {} feasible.\n",
                   with_missed, worst.size());
  std::vector<double> ratios;
  for (const ScenarioRuns& s : all)
    for (std::size_t j = 0; j < s.runs[2].size(); ++j) ratios.push_back(s.runs[2][j].time_ms / s.runs[0][j].time_ms);
  t += fmt::format("CMA-ES at equal wall time took {} (p1 / median / p99) of the planner's time per run.\n",
                   quantiles(ratios, {0.01, 0.5, 0.99}, false) + "x");
  t += fmt::format("\nWorst {} scenarios by the default planner's worst gap over seeds:\n\n", worst_listed);
  t += "| scenario | worst gap | median gap | false infeasible | time median / max, ms |\n|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < worst.size() && i < worst_listed; ++i) {
    const ScenarioRuns& s = *worst[i].s;
    std::vector<double> times;
    for (const Run& r : s.runs[0]) times.push_back(r.time_ms);
    t += fmt::format("| {} | {} | {} | {}/{} | {:.3g} / {:.3g} |\n", s.name, percent(worst[i].worst_gap),
                     percent(worst[i].median_gap), worst[i].missed, s.runs[0].size(), percentile(times, 0.5),
                     percentile(times, 1.0));
  }
  return t;
}

int bench_suite(const SuiteArgs& args) {
  require_greater("--seeds", args.seeds, 0.0);
  const std::vector<fs::path> files = suite_files(args.dir);
  std::vector<fs::path> inputs(files.begin(), files.end());
  inputs.push_back(best_known_file(args));
  Outputs outputs(inputs, args.quiet);
  outputs.claim("the table", "-");
  outputs.claim("--out", args.out);
  const json known = read_json(best_known_file(args)).value("scenarios", json::object());
  for (const fs::path& f : files)
    if (!known.contains(f.filename().string()))
      throw Error(fmt::format("{}: no entry in {} (run --refresh-best-known)", f.string(), best_known_file(args)));
  std::vector<ScenarioRuns> all(files.size());
  std::mutex mutex;
  std::size_t done = 0;
  const auto start = std::chrono::steady_clock::now();
  detail::parallel_for(files.size(), std::max(1u, args.threads), [&](std::size_t i) {
    all[i] = bench_one(files[i], known[files[i].filename().string()], args.seeds);
    const std::lock_guard<std::mutex> lock(mutex);
    log(args.quiet, progress_line(all[i], ++done, files.size()));
    const ScenarioRuns& s = all[i];
    for (int k = 0; k < solver_count; ++k)
      for (std::size_t j = 0; j < s.runs[k].size(); ++j) {
        const Run& r = s.runs[k][j];
        if (s.feasible && r.planned && r.risk < s.best * (1.0 - below_best_share))
          std::cerr << fmt::format("warning: {} seed {}: {} found risk {:.9g} below best known {:.9g} (gap {}): "
                                   "refresh best_known.json\n", s.name, j + 1, solver_keys[k], r.risk, s.best,
                                   percent(run_gap(s, r)));
        else if (!s.feasible && r.planned)
          std::cerr << fmt::format("warning: {} seed {}: {} found a path (risk {:.9g}) on a scenario best known "
                                   "as infeasible: refresh best_known.json\n", s.name, j + 1, solver_keys[k], r.risk);
      }
  });
  Summary m[solver_count];
  for (int k = 0; k < solver_count; ++k) m[k] = summarise(all, k);
  const std::string table = summary_table(args, all, m);
  if (outputs.has("--out")) {
    json result = {{"suite", args.dir}, {"seeds", args.seeds}, {"threads", std::max(1u, args.threads)},
                   {"equal_wall_time", "first CMA-ES budget = the planner run's wall time / CMA-ES ms per evaluation (median "
                                       "of this scenario's equal-evaluation runs, setup included), rescaled by the "
                                       "measured time up to 3 times until the run takes 0.8-1.25x the planner's"},
                   {"wall_time_s", ms_since(start) / 1000.0}};
    for (int k = 0; k < solver_count; ++k) result["summary"][solver_keys[k]] = summary_json(m[k]);
    for (const ScenarioRuns& s : all) result["scenarios"][s.name] = runs_json(s);
    outputs.stage("--out", result.dump(1) + "\n");
  }
  outputs.stage("the table", table);
  outputs.commit();
  log(args.quiet, fmt::format("bench --suite: {:.0f} s", ms_since(start) / 1000.0));
  return exit_ok;
}

}  // namespace

int run_bench_suite(const SuiteArgs& args) { return args.refresh ? refresh_best_known(args) : bench_suite(args); }

}  // namespace riskpath::cli
