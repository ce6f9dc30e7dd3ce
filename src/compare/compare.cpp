#include "riskpath/compare/compare.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>
#include <mutex>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "detail/parallel.hpp"
#include "riskpath/compare/baselines.hpp"
#include "riskpath/error.hpp"
#include "riskpath/io/result_io.hpp"
#include "riskpath/plan/cubic_baseline.hpp"
#include "riskpath/units.hpp"

namespace riskpath {
namespace {

using nlohmann::json;

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

RunRecord record_of(const PlanningProblem& problem, const AvoidanceParams& params, const Evaluation& e) {
  const AvoidancePath path = path_of(problem, params);
  RunRecord r;
  r.feasible = e.feasible();
  r.risk = e.metrics.risk;
  r.length_m = e.metrics.length_m;
  r.max_curvature = e.metrics.max_curvature;
  r.max_heading_deg = to_deg(e.metrics.max_heading_rad);
  r.min_distance_m = e.metrics.min_distance_m;
  r.pieces = {path.first(), path.second()};
  return r;
}

double median(std::vector<double> v) {
  if (v.empty()) return nan;
  std::sort(v.begin(), v.end());
  const std::size_t k = v.size() / 2;
  return v.size() % 2 ? v[k] : 0.5 * (v[k - 1] + v[k]);
}

AlgorithmSummary summarise(const std::vector<RunRecord>& runs, double best_known) {
  AlgorithmSummary s;
  std::vector<std::size_t> feasible;
  std::vector<double> evaluations, times, risks, lengths, gaps;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const RunRecord& r = runs[i];
    evaluations.push_back(static_cast<double>(r.evaluations));
    times.push_back(r.time_ms);
    if (!r.feasible) continue;
    feasible.push_back(i);
    risks.push_back(r.risk);
    lengths.push_back(r.length_m);
    gaps.push_back(100.0 * (r.risk - best_known) / best_known);
  }
  s.feasible_share = runs.empty() ? 0.0 : static_cast<double>(feasible.size()) / static_cast<double>(runs.size());
  s.median_evaluations = median(evaluations);
  s.median_time_ms = median(times);
  s.median = median(risks);
  s.median_length_m = median(lengths);
  s.median_gap_percent = median(gaps);
  s.best = s.worst = s.peak_curvature = s.peak_heading_deg = nan;
  if (feasible.empty()) return s;
  s.best = *std::min_element(risks.begin(), risks.end());
  s.worst = *std::max_element(risks.begin(), risks.end());
  std::stable_sort(feasible.begin(), feasible.end(),
                   [&](std::size_t a, std::size_t b) { return runs[a].risk < runs[b].risk; });
  s.median_run = feasible[(feasible.size() - 1) / 2];
  s.peak_curvature = runs[*s.median_run].max_curvature;
  s.peak_heading_deg = runs[*s.median_run].max_heading_deg;
  return s;
}

/// Points every `spacing` m of arc length along consecutive pieces, and the end point.
json path_points(const std::vector<BezierCurve>& pieces, double spacing) {
  json out = json::array();
  const auto add = [&out](Vec2 p) { out.push_back(json::array({number_or_null(p.x), number_or_null(p.y)})); };
  double offset = 0.0;  // arc length at the start of the piece
  std::int64_t k = 0;   // next sample at s = k * spacing
  for (const BezierCurve& q : pieces) {
    const double length = q.arc_length();
    for (; static_cast<double>(k) * spacing - offset <= length; ++k)
      add(q.point(q.parameter_at_length(static_cast<double>(k) * spacing - offset)));
    offset += length;
  }
  if (!pieces.empty() && static_cast<double>(k - 1) * spacing < offset - 1e-9) add(pieces.back().point(1.0));
  return out;
}

std::string cell(double value, int digits) { return std::isfinite(value) ? fmt::format("{:.{}f}", value, digits) : "–"; }

}  // namespace

RunRecord run_algorithm(const std::string& algorithm, const Scenario& scenario, std::int64_t budget,
                        std::uint64_t seed, std::string* settings) {
  const PlanningProblem& problem = scenario.problem;
  RunRecord r;
  std::string how;
  if (const std::optional<Algorithm> planner = planner_named(algorithm)) {
    OptimizerSettings s = scenario.optimizer;
    s.algorithm = *planner;
    s.time_budget_ms = 0.0;  // an evaluation budget, not a deadline
    s = settings_for_budget(s, budget);
    s.iga.seed = seed;
    const PlanResult p = plan(problem, s);
    r = record_of(problem, p.params, p.evaluation);
    r.evaluations = p.optimizer.evaluations;
    r.time_ms = p.runtime_ms;
    how = *planner == Algorithm::iga
              ? fmt::format("population {}, {} generations", s.iga.population, s.iga.generations)
              : fmt::format("{} samples, successive-halving COBYLA from {} starts, polish <= {} evaluations",
                            s.fast.samples, s.fast.starts, s.fast.local.polish_evaluations);
  } else if (algorithm == cubic_baseline_name) {
    const CubicGaParams p = cubic_settings_for_budget(budget, seed);
    const auto start = std::chrono::steady_clock::now();
    const CubicGaResult c = run_cubic_ga(problem, p);
    r.time_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    r.feasible = c.metrics.collision_free;
    r.within_limits = c.metrics.within_limits;
    r.risk = c.metrics.risk;
    r.length_m = c.metrics.length_m;
    r.max_curvature = c.metrics.max_curvature;
    r.max_heading_deg = to_deg(c.metrics.max_heading_rad);
    r.min_distance_m = c.metrics.min_distance_m;
    r.evaluations = c.evaluations;
    r.pieces = c.pieces;
    how = fmt::format("{} cubic pieces, population {}, {} generations, elite {}", p.pieces, p.population,
                      p.generations, p.elite);
  } else {
    const BaselineRun b = run_baseline(algorithm, problem, budget, seed);
    r = record_of(problem, b.params, b.evaluation);
    r.evaluations = b.evaluations;
    r.time_ms = b.time_ms;
    how = b.settings;
  }
  r.seed = seed;
  if (settings) *settings = how;
  return r;
}

Comparison run_comparison(const Scenario& scenario, const CompareSettings& settings, const CompareProgress& progress) {
  validate(settings, scenario.optimizer);
  const std::vector<std::string> names = settings.algorithms.empty() ? comparison_algorithms() : settings.algorithms;
  Comparison c;
  c.scenario = std::filesystem::path(scenario.source).filename().string();
  c.budget = compare_budget(settings, scenario.optimizer);
  c.runs = settings.runs;
  for (const std::string& n : names) c.algorithms.push_back({n, {}, std::vector<RunRecord>(settings.runs), {}});

  // Seed-major order, so that every algorithm's first run (and any budget error) comes early.
  const std::size_t total = names.size() * static_cast<std::size_t>(settings.runs);
  std::mutex mutex;
  std::size_t done = 0;
  detail::parallel_for(total, settings.threads, [&](std::size_t job) {
    AlgorithmComparison& a = c.algorithms[job % names.size()];
    const std::size_t run = job / names.size();
    std::string how;
    a.runs[run] = run_algorithm(a.name, scenario, c.budget, run + 1, run == 0 ? &how : nullptr);
    const std::lock_guard<std::mutex> lock(mutex);
    if (run == 0) a.settings = how;
    ++done;
    if (progress) progress(done, total);
  });

  if (settings.best_known_risk) {
    c.best_known.risk = *settings.best_known_risk;
    c.best_known.method = "given (--best-known)";
  } else {
    c.best_known = best_known(scenario.problem, c.budget, settings.threads);
  }
  for (AlgorithmComparison& a : c.algorithms) a.summary = summarise(a.runs, c.best_known.risk);
  return c;
}

json comparison_to_json(const Scenario& scenario, const Comparison& c, double spacing_m) {
  require_greater("spacing", spacing_m, 0.0);
  json out = {{"scenario", c.scenario}, {"budget_evaluations", c.budget}, {"runs", c.runs}};
  json best = {{"risk", number_or_null(c.best_known.risk)}, {"method", c.best_known.method}};
  if (c.best_known.evaluations > 0) {
    best["params"] = params_json(c.best_known.params);
    best["length_m"] = number_or_null(c.best_known.evaluation.metrics.length_m);
    best["evaluations"] = c.best_known.evaluations;
  }
  out["best_known"] = std::move(best);
  out.update(context_json(scenario));  // risk, limits and frame, as every result JSON has them
  json algorithms = json::array();
  for (const AlgorithmComparison& a : c.algorithms) {
    const AlgorithmSummary& s = a.summary;
    json summary = {{"best", number_or_null(s.best)},
                    {"median", number_or_null(s.median)},
                    {"worst", number_or_null(s.worst)},
                    {"feasible_share", number_or_null(s.feasible_share)},
                    {"median_length_m", number_or_null(s.median_length_m)},
                    {"peak_curvature", number_or_null(s.peak_curvature)},
                    {"peak_heading_deg", number_or_null(s.peak_heading_deg)},
                    {"median_evaluations", number_or_null(s.median_evaluations)},
                    {"median_time_ms", number_or_null(s.median_time_ms)},
                    {"median_gap_percent", number_or_null(s.median_gap_percent)},
                    {"median_seed", s.median_run ? json(a.runs[*s.median_run].seed) : json(nullptr)}};
    json runs = json::array();
    std::size_t within = 0;
    for (const RunRecord& r : a.runs) {
      json run = {{"seed", r.seed},
                  {"feasible", r.feasible},
                  {"risk", r.feasible ? number_or_null(r.risk) : json(nullptr)},
                  {"length_m", number_or_null(r.length_m)},
                  {"max_curvature", number_or_null(r.max_curvature)},
                  {"max_heading_deg", number_or_null(r.max_heading_deg)},
                  {"min_distance_m", number_or_null(r.min_distance_m)},
                  {"evaluations", r.evaluations},
                  {"time_ms", number_or_null(r.time_ms)}};
      if (r.within_limits) {
        run["within_limits"] = *r.within_limits;
        within += *r.within_limits ? 1 : 0;
      }
      runs.push_back(std::move(run));
    }
    if (!a.runs.empty() && a.runs.front().within_limits) {
      summary["within_limits_share"] = static_cast<double>(within) / static_cast<double>(a.runs.size());
    }
    algorithms.push_back({{"name", a.name},
                          {"settings", a.settings},
                          {"summary", std::move(summary)},
                          {"runs", std::move(runs)},
                          {"median_path", s.median_run ? path_points(a.runs[*s.median_run].pieces, spacing_m) : json::array()}});
  }
  out["algorithms"] = std::move(algorithms);
  return out;
}

std::string comparison_markdown(const Comparison& c) {
  std::string out = fmt::format(
      "{}: {} evaluations per run, {} runs (seeds 1..{}); best known {} ({})\n\n"
      "| algorithm | best | median | worst | feasible | median length m | peak k 1/m | peak heading deg | "
      "evaluations | median ms | median gap % |\n"
      "|---|---|---|---|---|---|---|---|---|---|---|\n",
      c.scenario, c.budget, c.runs, c.runs, cell(c.best_known.risk, 5), c.best_known.method);
  bool cubic = false;
  for (const AlgorithmComparison& a : c.algorithms) {
    const AlgorithmSummary& s = a.summary;
    std::string feasible = fmt::format("{:.0f}%", 100.0 * s.feasible_share);
    if (!a.runs.empty() && a.runs.front().within_limits) {
      cubic = true;
      const auto within = std::count_if(a.runs.begin(), a.runs.end(), [](const RunRecord& r) { return *r.within_limits; });
      feasible += fmt::format(" ({:.0f}% within limits)*", 100.0 * static_cast<double>(within) / static_cast<double>(a.runs.size()));
    }
    out += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {:.0f} | {} | {} |\n", a.name, cell(s.best, 4),
                       cell(s.median, 4), cell(s.worst, 4), feasible, cell(s.median_length_m, 2),
                       cell(s.peak_curvature, 4), cell(s.peak_heading_deg, 1), s.median_evaluations,
                       cell(s.median_time_ms, 0), cell(s.median_gap_percent, 3));
  }
  out += "\nRisk over feasible runs; peak curvature and heading of the median run; evaluations and time: medians "
         "over all runs.\n";
  if (cubic) {
    out += fmt::format("* {}: feasible = collision-free (its own criterion); its fitness ignores the curvature and "
                       "heading limits.\n", cubic_baseline_name);
  }
  return out;
}

}  // namespace riskpath
