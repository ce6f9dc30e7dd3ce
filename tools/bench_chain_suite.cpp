// riskpath bench --suite DIR on a suite of chain scenarios (several risks, roads that bend;
// docs/suite.md): plan_chain against the suite's best-known values, overall and by the number of
// risks and the road; --refresh-best-known computes those values from long runs.

#include "bench_suite.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <mutex>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "bench_stats.hpp"
#include "cli.hpp"
#include "detail/parallel.hpp"
#include "outputs.hpp"
#include "riskpath/error.hpp"
#include "riskpath/io/scenario.hpp"
#include "riskpath/plan/chain_planner.hpp"

namespace riskpath::cli {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

/// The chain planner with a large budget, for best-known values: 4x the samples, 2x the starts,
/// 2x the first round's evaluations, 3x the polish.
FastParams large_chain_planner() {
  FastParams p;
  p.samples = 512;
  p.starts = 16;
  p.local.first_evaluations = 80;
  p.local.polish_evaluations = 300;
  return p;
}
constexpr const char* large_chain_text = "512 samples, 16 starts of 80 evaluations, polish 300";

json refresh_one(const fs::path& file, int seeds, const json& previous, double& seconds) {
  const auto start = std::chrono::steady_clock::now();
  const Scenario scenario = load_scenario(file);
  const ChainFitness fitness(scenario.problem);
  double best = inf;
  std::vector<double> genes;
  std::string method;
  OptimizerSettings settings;
  settings.fast = large_chain_planner();
  for (int seed = 1; seed <= seeds; ++seed) {
    settings.iga.seed = static_cast<std::uint64_t>(seed);
    const ChainPlanResult r = plan_chain(scenario.problem, settings);
    if (r.status == PlanStatus::planned && r.evaluation.metrics.risk < best)
      best = r.evaluation.metrics.risk, genes = fitness.to_genes(r.params), method = fmt::format("plan_chain seed {} ({})", seed, large_chain_text);
  }
  if (previous.is_object() && previous.value("feasible", false) && previous.contains("genes")) {
    const std::vector<double> g = previous["genes"].get<std::vector<double>>();
    const Evaluation e = fitness.evaluate(fitness.to_params(g));
    if (e.feasible() && e.metrics.risk < best) best = e.metrics.risk, genes = g, method = previous.value("method", std::string("previous"));
  }
  seconds = ms_since(start) / 1000.0;
  const bool feasible = std::isfinite(best);
  return {{"feasible", feasible}, {"risk", feasible ? json(best) : json(nullptr)}, {"genes", feasible ? json(genes) : json(nullptr)},
          {"method", feasible ? method : std::string("no feasible chain found by any run")},
          {"seconds", std::round(seconds * 100.0) / 100.0}};
}

int refresh(const SuiteArgs& args, const std::vector<fs::path>& files, const std::string& out) {
  Outputs outputs(std::vector<fs::path>(files.begin(), files.end()), args.quiet);
  outputs.claim("the summary", "-");
  outputs.claim("--best-known", out);
  json previous = json::object();
  if (fs::exists(out)) previous = json::parse(std::ifstream(out)).value("scenarios", json::object());
  std::vector<json> entries(files.size());
  std::vector<double> seconds(files.size(), 0.0);
  std::mutex mutex;
  std::size_t done = 0;
  const auto start = std::chrono::steady_clock::now();
  detail::parallel_for(files.size(), std::max(1u, args.threads), [&](std::size_t i) {
    const std::string name = files[i].filename().string();
    entries[i] = refresh_one(files[i], args.refresh_seeds, previous.value(name, json(nullptr)), seconds[i]);
    const std::lock_guard<std::mutex> lock(mutex);
    log(args.quiet, fmt::format("[{}/{}] {}: {} ({:.1f} s)", ++done, files.size(), name,
                                entries[i]["feasible"].get<bool>() ? fmt::format("best known {:.9g}", entries[i]["risk"].get<double>())
                                                                   : std::string("no feasible chain found"),
                                seconds[i]));
  });
  json scenarios = json::object();
  int feasible = 0;
  for (std::size_t i = 0; i < files.size(); ++i) {
    scenarios[files[i].filename().string()] = entries[i];
    feasible += entries[i]["feasible"].get<bool>();
  }
  const json result = {
      {"generated_by", fmt::format("riskpath bench --suite {} --refresh-best-known --refresh-seeds {}", args.dir, args.refresh_seeds)},
      {"method", fmt::format("per scenario the least risk that passes ChainFitness::evaluate over plan_chain with {} over "
                             "seeds 1..{}, and the previous entry of this file if its chain still passes (so the file "
                             "only improves). Infeasible: no run found a feasible chain.",
                             large_chain_text, args.refresh_seeds)},
      {"scenarios", scenarios}};
  outputs.stage("--best-known", result.dump(1) + "\n");
  outputs.stage("the summary", fmt::format("{}: {} scenarios, {} feasible; {:.0f} s on {} thread(s)\n", out, files.size(),
                                           feasible, ms_since(start) / 1000.0, std::max(1u, args.threads)));
  outputs.commit();
  return exit_ok;
}

struct Group {
  int runs = 0, false_infeasible = 0;
  int planned_without_known = 0;  ///< plans of scenarios with no feasible best known: the file is stale
  std::vector<double> gaps, times_ms;
};

std::string row(const std::string& name, const Group& g) {
  const auto q = [](const std::vector<double>& v, double p, bool percent) {
    if (v.empty()) return std::string("-");
    const double x = percentile(v, p);
    return std::isinf(x) ? std::string("inf") : percent ? fmt::format("{:.3g}%", x) : fmt::format("{:.3g}", x);
  };
  return fmt::format("| {} | {} | {} | {} / {} / {} / {} | {} / {} / {} |", name, g.runs, g.false_infeasible, q(g.gaps, 0.5, true),
                     q(g.gaps, 0.9, true), q(g.gaps, 0.99, true), q(g.gaps, 1.0, true), q(g.times_ms, 0.5, false),
                     q(g.times_ms, 0.99, false), q(g.times_ms, 1.0, false));
}

json group_json(const Group& g) {
  const auto q = [](const std::vector<double>& v, double p) {
    if (v.empty()) return json(nullptr);
    const double x = percentile(v, p);
    return std::isfinite(x) ? json(x) : json(nullptr);
  };
  return {{"runs", g.runs}, {"false_infeasible", g.false_infeasible},
          {"gap_percent", {{"median", q(g.gaps, 0.5)}, {"p90", q(g.gaps, 0.9)}, {"p99", q(g.gaps, 0.99)}, {"max", q(g.gaps, 1.0)}}},
          {"time_ms", {{"median", q(g.times_ms, 0.5)}, {"p99", q(g.times_ms, 0.99)}, {"max", q(g.times_ms, 1.0)}}}};
}

int bench(const SuiteArgs& args, const std::vector<fs::path>& files, const std::string& known_file) {
  Outputs outputs(std::vector<fs::path>(files.begin(), files.end()), args.quiet);
  outputs.claim("the table", "-");
  if (!args.out.empty()) outputs.claim("--out", args.out);
  if (!fs::exists(known_file))
    throw Error(fmt::format("{}: no best-known file (run riskpath bench --suite {} --refresh-best-known)", known_file, args.dir));
  const json known = json::parse(std::ifstream(known_file)).at("scenarios");
  std::map<std::string, Group> groups;  // "all", "N risks", "straight", "bend"
  json runs = json::array();
  std::mutex mutex;
  detail::parallel_for(files.size(), std::max(1u, args.threads), [&](std::size_t i) {
    const std::string name = files[i].filename().string();
    if (!known.contains(name)) throw Error(fmt::format("{}: not in {} (refresh it)", name, known_file));
    const json& k = known[name];
    const Scenario scenario = load_scenario(files[i]);
    const bool feasible = k.at("feasible").get<bool>();
    const double best = feasible ? k.at("risk").get<double>() : inf;
    const std::size_t risks = scenario.problem.risks.size();
    for (int seed = 1; seed <= args.seeds; ++seed) {
      OptimizerSettings settings = scenario.optimizer;
      settings.iga.seed = static_cast<std::uint64_t>(seed);
      const ChainPlanResult r = plan_chain(scenario.problem, settings);
      const bool planned = r.status == PlanStatus::planned;
      const double gap = planned ? gap_percent(r.evaluation.metrics.risk, best) : inf;
      const std::lock_guard<std::mutex> lock(mutex);
      for (const std::string& key : {std::string("all"), fmt::format("{} risk{}", risks, risks == 1 ? "" : "s"),
                                     std::string(scenario.problem.road ? "road that bends" : "straight road")}) {
        Group& g = groups[key];
        if (!feasible) {
          g.planned_without_known += planned;
          continue;
        }
        ++g.runs;
        g.false_infeasible += !planned;
        g.gaps.push_back(gap);
        g.times_ms.push_back(r.runtime_ms);
      }
      runs.push_back({{"scenario", name}, {"seed", seed}, {"planned", planned},
                      {"risk", planned ? json(r.evaluation.metrics.risk) : json(nullptr)},
                      {"gap_percent", std::isfinite(gap) && feasible ? json(gap) : json(nullptr)},
                      {"time_ms", r.runtime_ms}, {"evaluations", r.optimizer.evaluations}});
    }
    log(args.quiet, fmt::format("{}: {} risks done", name, risks));
  });
  std::string table = fmt::format("{} ({} scenarios, seeds 1..{}, plan_chain against {}; feasible scenarios only)\n\n",
                                  args.dir, files.size(), args.seeds, known_file);
  table += "| group | runs | false infeasible | gap median / p90 / p99 / max | time ms median / p99 / max |\n|---|---|---|---|---|\n";
  json summary = json::object();
  for (const auto& [key, g] : groups) {
    table += row(key, g) + "\n";
    summary[key] = group_json(g);
  }
  if (groups["all"].planned_without_known > 0)
    table += fmt::format("\n{} runs planned a scenario the best-known file has no path for: refresh it\n",
                         groups["all"].planned_without_known);
  std::sort(runs.begin(), runs.end(), [](const json& a, const json& b) {
    return std::pair(a["scenario"].get<std::string>(), a["seed"].get<int>()) < std::pair(b["scenario"].get<std::string>(), b["seed"].get<int>());
  });
  outputs.stage("the table", table);
  if (!args.out.empty()) outputs.stage("--out", json({{"groups", summary}, {"runs", runs}}).dump(1) + "\n");
  outputs.commit();
  return exit_ok;
}

}  // namespace

bool is_chain_suite(const std::string& dir) {
  if (!fs::is_directory(dir)) return false;
  const std::vector<fs::path> files = suite_files(dir);
  const bool chain = needs_chain(load_scenario(files.front()).problem);
  for (const fs::path& f : files)
    if (needs_chain(load_scenario(f).problem) != chain)
      throw Error(fmt::format("--suite {}: {} and {} need different planners; a suite is of one kind", dir,
                              files.front().filename().string(), f.filename().string()));
  return chain;
}

int run_bench_chain_suite(const SuiteArgs& args) {
  const std::vector<fs::path> files = suite_files(args.dir);
  const std::string known = args.best_known.empty() ? (fs::path(args.dir) / "best_known.json").string() : args.best_known;
  return args.refresh ? refresh(args, files, known) : bench(args, files, known);
}

}  // namespace riskpath::cli
