// riskpath plan / evaluate: plan the avoidance path of a scenario, or report on one given curve,
// and write the result JSON, waypoint CSV and GeoJSON.

#include <algorithm>
#include <array>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "cli.hpp"
#include "detail/parallel.hpp"
#include "outputs.hpp"
#include "riskpath/error.hpp"
#include "riskpath/io/result_io.hpp"
#include "riskpath/units.hpp"

namespace riskpath::cli {
namespace {

using nlohmann::json;

/// Options both subcommands share.
struct CommonArgs {
  std::string scenario;
  std::string out;
  std::string csv;
  std::string geojson;
  std::string plot;
  std::string ros_path;
  std::string ros_frame_id = "map";
  std::string frame = "path";
  double spacing_m = OutputOptions{}.spacing_m;
  bool quiet = false;
};

void add_common_options(CLI::App& command, CommonArgs& args) {
  command.add_option("scenario", args.scenario, "Scenario file (YAML or JSON)")->required();
  command.add_option("--out", args.out, "Write the result JSON to this file instead of stdout")
      ->check(file_name());
  command.add_option("--csv", args.csv, "Write the waypoints as CSV to this file")
      ->check(file_name());
  command.add_option("--geojson", args.geojson, "Write the path as GeoJSON to this file (geodetic scenarios)")
      ->check(file_name());
  command.add_option("--plot", args.plot, "Draw the figure of the result to this file (.png, .svg, .pdf)")
      ->check(file_name());
  command.add_option("--spacing", args.spacing_m, "Waypoint spacing along the path, m")->capture_default_str();
  command.add_option("--frame", args.frame,
                     "Waypoints (JSON, CSV) in the path frame, or in the scenario's: local x, y, or metres east/north of "
                     "start (geodetic), with yaw_rad, t_s and speed_mps")
      ->check(CLI::IsMember({"path", "scenario"}))
      ->capture_default_str();
  command.add_option("--ros-path", args.ros_path, "Write the path as JSON shaped like nav_msgs/Path (scenario frame)")
      ->check(file_name());
  command.add_option("--ros-frame-id", args.ros_frame_id, "header.frame_id of --ros-path")->capture_default_str();
  command.add_flag("-q,--quiet", args.quiet,
                   "No progress or summary on stderr (errors, and the one line of an exit-2 outcome, still go there)");
}

/// The output options --spacing and --frame give.
OutputOptions frame_options(const CommonArgs& args) {
  return {args.spacing_m, "--spacing", args.frame == "scenario" ? WaypointFrame::scenario : WaypointFrame::path};
}

/// A run's inputs after the checks that need no planning.
struct Run {
  Scenario scenario;
  OutputOptions options;
  std::string name;  ///< the scenario's file name, for messages
  std::string ros_frame_id;  ///< --ros-path's header.frame_id
};

Run load(const CommonArgs& args) {
  require_greater("--spacing", args.spacing_m, 0.0);
  Run run{load_scenario(args.scenario), frame_options(args), std::filesystem::path(args.scenario).filename().string(),
          args.ros_frame_id};
  if (!args.geojson.empty() && run.scenario.frame != Frame::geodetic) {
    throw Error(fmt::format("--geojson needs a geodetic scenario ({} has frame: {})", run.name,
                            to_string(run.scenario.frame)));
  }
  return run;
}

/// Largest |x1..x4, h| `evaluate` takes, m: the scenario's coordinates are capped alike (model/problem.hpp).
constexpr double max_params_m = 1e6;

/// Parses --params: comma-separated finite numbers within +-max_params_m, exactly as many as
/// `names` has (`what` says what they are where the count is wrong).
std::vector<double> parse_numbers(const std::string& text, const std::vector<std::string>& names, const std::string& what) {
  std::vector<std::string> parts;
  for (std::size_t begin = 0;;) {
    const std::size_t comma = text.find(',', begin);
    parts.push_back(text.substr(begin, comma - begin));
    if (comma == std::string::npos) break;
    begin = comma + 1;
  }
  if (parts.size() != names.size()) {
    throw Error(fmt::format("--params = \"{}\": needs {} comma-separated numbers {}, got {}", echo(text), names.size(), what,
                            parts.size()));
  }
  std::vector<double> values(parts.size());
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const std::string& part = parts[i];
    const char* first = part.data();
    const char* last = first + part.size();
    while (first < last && *first == ' ') ++first;
    while (last > first && last[-1] == ' ') --last;
    const auto [end, ec] = std::from_chars(first, last, values[i]);
    if (ec != std::errc() || end != last || first == last) {
      throw Error(fmt::format("--params {} = \"{}\": not a number", names[i], echo(part)));
    }
    require_finite(fmt::format("--params {}", names[i]), values[i]);
    if (!(std::abs(values[i]) <= max_params_m)) {
      throw_field_error(fmt::format("--params {}", names[i]), values[i],
                        fmt::format("must be within +-{:.0e} m (the extent of the path frame)", max_params_m));
    }
  }
  return values;
}

/// Parses "x1,x2,x3,x4,h": the paper's curve.
AvoidanceParams parse_params(const std::string& text) {
  const std::vector<double> v = parse_numbers(text, {"x1", "x2", "x3", "x4", "h"}, "x1,x2,x3,x4,h");
  return {v[0], v[1], v[2], v[3], v[4]};
}

/// Parses a chain's genes (ChainFitness::to_genes): each inner knot's offset, then each segment's
/// shares p1..p4, then the exit length.
ChainParams parse_chain_params(const std::string& text, const ChainFitness& fitness) {
  const std::size_t knots = fitness.knot_x_m().size();
  std::vector<std::string> names;
  for (std::size_t i = 0; i < knots; ++i) names.push_back(fmt::format("offsets_m[{}]", i));
  for (std::size_t i = 0; i <= knots; ++i)
    for (const char* p : {"p1", "p2", "p3", "p4"}) names.push_back(fmt::format("shapes[{}].{}", i, p));
  names.push_back("exit_length_m");
  const std::vector<double> genes =
      parse_numbers(text, names, fmt::format("(the {} knots' offsets, each of the {} segments' p1..p4, the exit length)",
                                             knots, knots + 1));
  return fitness.to_params(genes);
}

/// "risk 21.35 (edge), length 23.10 m, max |k| ... min distance 5.10 m": a curve's metrics
/// against the problem's limits.
std::string metrics_summary(const PlanningProblem& problem, const PathMetrics& m) {
  const Vehicle& vehicle = problem.vehicle;
  return fmt::format(
      "risk {:.2f} ({}), length {:.2f} m, max |k| {:.4f} of {:.4f} 1/m, max heading {:.1f} of {:.1f} deg, "
      "min distance {:.2f} m",
      m.risk, to_string(problem.risk_distance), m.length_m, m.max_curvature, max_curvature(vehicle),
      to_deg(m.max_heading_rad), to_deg(vehicle.max_heading_rad), m.min_distance_m);
}

/// Claims the run's outputs before any work (outputs.hpp): the result JSON (--out, else stdout),
/// --csv, --geojson and the figure.
void claim_outputs(Outputs& outputs, const CommonArgs& args) {
  outputs.claim_result("--out", args.out);
  outputs.claim("--csv", args.csv);
  outputs.claim("--geojson", args.geojson);
  outputs.claim("--ros-path", args.ros_path);
  outputs.claim("--plot", args.plot, OutputKind::figure);
}

/// The result JSON of a run in the given output options (waypoint frame, spacing).
using ResultJson = std::function<json(const OutputOptions&)>;

/// Stages the result JSON, the figure (--plot, titled with the scenario's name; drawn from the
/// path frame's waypoints, whatever --frame says) and, for a path's `samples` (output_samples) and
/// its `risk`, the CSV, GeoJSON and ROS path; without a path (infeasible) those are dropped.
void stage_outputs(Outputs& outputs, const Run& run, const ResultJson& result, const std::vector<PathSample>* samples,
                   double risk) {
  const json result_json = result(run.options);
  const std::string json_text = result_json.dump(2) + "\n";
  outputs.stage("--out", json_text);
  if (samples) {
    if (outputs.has("--csv")) outputs.stage("--csv", waypoints_csv(run.scenario, *samples, run.options.frame));
    if (outputs.has("--geojson")) outputs.stage("--geojson", path_geojson(run.scenario, *samples, risk).dump(2) + "\n");
    if (outputs.has("--ros-path"))
      outputs.stage("--ros-path", ros_path_json(run.scenario, *samples, run.ros_frame_id).dump(2) + "\n");
  } else {
    for (const char* option : {"--csv", "--geojson", "--ros-path"})
      if (outputs.has(option)) outputs.drop(option);
  }
  if (!outputs.has("--plot")) return;
  OutputOptions path_frame = run.options;
  path_frame.frame = WaypointFrame::path;
  outputs.stage_figure("--plot", run.options.frame == WaypointFrame::path ? json_text : result(path_frame).dump(), run.name);
}

void log(const CommonArgs& args, const std::string& line) { cli::log(args.quiet, line); }

/// Command-line overrides of the scenario's optimizer settings.
struct PlanOverrides {
  std::optional<std::uint64_t> seed;
  std::optional<double> time_budget_ms;
  std::optional<Algorithm> algorithm;  // the other algorithm keeps its own default sizes
  void apply(OptimizerSettings& settings) const {
    if (seed) settings.iga.seed = *seed;
    if (time_budget_ms) settings.time_budget_ms = *time_budget_ms;
    if (algorithm) switch_algorithm(settings, *algorithm);
  }
};

std::string describe(const OptimizerSettings& s) {
  std::string text = s.algorithm == Algorithm::fast
                         ? fmt::format("fast, {} samples, {} starts", s.fast.samples, s.fast.starts)
                         : fmt::format("iga, population {}, {} generations", s.iga.population, s.iga.generations);
  if (s.time_budget_ms > 0) text += fmt::format(", time budget {} ms", s.time_budget_ms);
  return text + fmt::format(", seed {}", s.iga.seed);
}

/// A plan of either planner, as the CLI reports it.
struct Outcome {
  ResultJson result;            ///< the result JSON
  bool planned = false;
  std::vector<std::string> reasons;  ///< the broken limits of the closest candidate, where not planned
  std::string argument;         ///< the proof that no path exists, where there is one
  std::function<std::vector<PathSample>()> samples;  ///< the path every --spacing, where planned
  PathMetrics metrics;
  std::int64_t evaluations = 0;
  double runtime_ms = 0.0;
  bool converged = true;
  std::string fallback;  ///< why the chain planned a one-risk scenario, where it did
};

/// The paper's two quintics (plan), with settings_before_chain's settings.
Outcome plan_paper(const Scenario& scenario, const OutputOptions& options) {
  Outcome o;
  const OptimizerSettings settings = settings_before_chain(scenario.problem, scenario.optimizer);
  const auto r = std::make_shared<const PlanResult>(plan(scenario.problem, settings));
  o.result = [&scenario, r](const OutputOptions& opt) { return plan_to_json(scenario, *r, opt); };
  o.planned = r->status == PlanStatus::planned;
  o.samples = [&scenario, r, options] { return output_samples(path_of(scenario.problem, r->params), options); };
  o.reasons = r->reasons, o.argument = r->argument, o.metrics = r->evaluation.metrics;
  o.evaluations = r->optimizer.evaluations, o.runtime_ms = r->runtime_ms, o.converged = r->converged;
  return o;
}

/// A chain (plan_chain) with `settings`.
Outcome plan_chain_of(const Scenario& scenario, const OptimizerSettings& settings, const OutputOptions& options) {
  Outcome o;
  const auto r = std::make_shared<const ChainPlanResult>(plan_chain(scenario.problem, settings));
  o.result = [&scenario, r](const OutputOptions& opt) { return chain_plan_to_json(scenario, *r, opt); };
  o.planned = r->status == PlanStatus::planned;
  o.samples = [&scenario, r, options] {
    return output_samples(ChainFitness(scenario.problem).chain(r->params), scenario.problem.road, options);
  };
  o.reasons = r->reasons, o.argument = r->argument, o.metrics = r->evaluation.metrics;
  o.evaluations = r->optimizer.evaluations, o.runtime_ms = r->runtime_ms, o.converged = r->optimizer.converged;
  return o;
}

/// Plans the scenario: the paper's two quintics (plan), or a chain (plan_chain) where the problem
/// is the chain's (several risks, a road that bends, a risk with its own keep-out radius). Where
/// the paper's planner finds no path and chain_plans_instead says so (a start state off the
/// global path), the chain plans it (as `simulate` does) within what is left of the time budget;
/// where the chain finds none either, the paper's result stands, its reasons saying so.
Outcome plan_scenario(const Scenario& scenario, const OutputOptions& options) {
  require_planner_for(scenario.problem, scenario.optimizer);
  if (needs_chain(scenario.problem)) return plan_chain_of(scenario, scenario.optimizer, options);
  Outcome paper = plan_paper(scenario, options);
  if (paper.planned || !chain_plans_instead(scenario.problem, scenario.optimizer)) return paper;
  OptimizerSettings rest = scenario.optimizer;
  if (rest.time_budget_ms > 0.0) {
    if (paper.runtime_ms >= rest.time_budget_ms) return paper;
    rest.time_budget_ms -= paper.runtime_ms;
  }
  Outcome chain = plan_chain_of(scenario, rest, options);
  if (!chain.planned) {
    paper.reasons.push_back(fmt::format("nor by the knot chain: {}", fmt::join(chain.reasons, "; ")));
    return paper;
  }
  chain.fallback = paper.argument.empty()
                       ? fmt::format("the paper's planner found no path from this start state in {:.1f} ms; planned by "
                                     "the knot chain", paper.runtime_ms)
                       : fmt::format("no path in the paper's family from this start state ({}); planned by the knot "
                                     "chain after {:.1f} ms on that", paper.argument, paper.runtime_ms);
  return chain;
}

int run_plan(const CommonArgs& args, const PlanOverrides& overrides) {
  Outputs outputs({args.scenario}, args.quiet);
  claim_outputs(outputs, args);
  Run run = load(args);
  OptimizerSettings& settings = run.scenario.optimizer;
  overrides.apply(settings);
  require_planner_for(run.scenario.problem, settings);
  log(args, fmt::format("{}: planning with {}{}", run.name, describe(settings),
                        run.scenario.problem.risks.size() > 1 ? fmt::format(", past {} risks", run.scenario.problem.risks.size()) : ""));

  const Outcome o = plan_scenario(run.scenario, run.options);
  if (!o.planned) {
    stage_outputs(outputs, run, o.result, nullptr, 0.0);
    outputs.commit();
    std::string skipped;
    if (!args.csv.empty()) skipped += " --csv";
    if (!args.geojson.empty()) skipped += " --geojson";
    if (!args.ros_path.empty()) skipped += " --ros-path";
    std::cerr << fmt::format("riskpath: no feasible path{}; the closest candidate found misses by: {}{}\n",
                             o.argument.empty() ? "" : fmt::format(" ({})", o.argument), fmt::join(o.reasons, "; "),
                             skipped.empty() ? "" : fmt::format(" (not written, an earlier file there removed:{})", skipped));
    return exit_infeasible;
  }
  const std::vector<PathSample> samples = o.samples();
  stage_outputs(outputs, run, o.result, &samples, o.metrics.risk);
  outputs.commit();
  if (!o.fallback.empty()) log(args, fmt::format("{}: {}", run.name, o.fallback));
  log(args, fmt::format("{}: planned, {}, {} evaluations, {:.1f} ms{}", run.name,
                        metrics_summary(run.scenario.problem, o.metrics), o.evaluations, o.runtime_ms,
                        o.converged ? "" : " (time budget reached before convergence)"));
  return exit_ok;
}

/// The scenario files of a batch: the YAML/JSON files of a directory (sorted), or the lines of a
/// list file (relative paths against the list's folder; blank lines and # comments skipped).
/// `skipped` gets a line for each directory entry with a scenario's extension that is not a
/// regular file (a dangling link, a folder), which is not planned.
std::vector<std::filesystem::path> batch_files(const std::filesystem::path& source, std::vector<std::string>& skipped) {
  std::vector<std::filesystem::path> files;
  if (std::filesystem::is_directory(source)) {
    for (const auto& entry : std::filesystem::directory_iterator(source)) {
      const std::string ext = entry.path().extension().string();
      if (ext != ".yaml" && ext != ".yml" && ext != ".json") continue;
      std::error_code ec;
      if (entry.is_regular_file(ec)) {
        files.push_back(entry.path());
      } else {
        const char* what = entry.is_symlink(ec) && !std::filesystem::exists(entry.path(), ec) ? "a link that leads nowhere"
                           : entry.is_directory(ec)                                       ? "a folder"
                                                                                          : "not a regular file";
        skipped.push_back(fmt::format("{}: skipped: {}", entry.path().filename().string(), what));
      }
    }
    std::sort(files.begin(), files.end());
    std::sort(skipped.begin(), skipped.end());
  } else {
    check_input_file(source, max_scenario_bytes);
    std::ifstream in(source);
    if (!in) throw Error(fmt::format("{}: cannot read the list of scenarios", source.string()));
    for (std::string line; std::getline(in, line);) {
      const auto first = line.find_first_not_of(" \t\r");
      if (first == std::string::npos || line[first] == '#') continue;
      const auto last = line.find_last_not_of(" \t\r");
      const std::filesystem::path p = line.substr(first, last - first + 1);
      files.push_back(p.is_absolute() ? p : source.parent_path() / p);
    }
  }
  if (files.empty()) throw Error(fmt::format("{}: no scenario files", source.string()));
  return files;
}

/// The result file of each scenario in `out_dir`, checked before any planning: no two scenarios
/// (dup.yaml, dup.yml, dup.json) may share a result name, `out_dir` may not be a folder of an
/// input, and no result may replace anything but a regular file.
std::vector<std::filesystem::path> batch_results(const std::vector<std::filesystem::path>& files,
                                                 const std::filesystem::path& out_dir) {
  std::vector<std::filesystem::path> results;
  for (std::size_t i = 0; i < files.size(); ++i) {
    const std::filesystem::path folder = files[i].has_parent_path() ? files[i].parent_path() : ".";
    if (std::filesystem::exists(out_dir) && same_file(folder, out_dir)) {
      throw Error(fmt::format("--out-dir {}: is the folder of the input {}; give the results a folder of their own",
                              out_dir.string(), files[i].string()));
    }
    results.push_back(out_dir / (files[i].stem().string() + ".json"));
    for (std::size_t k = 0; k < i; ++k) {
      if (results[k].filename() == results[i].filename()) {
        throw Error(fmt::format("--out-dir: {} and {} would both write {}; rename one", files[k].string(),
                                files[i].string(), results[i].filename().string()));
      }
    }
    if (std::filesystem::exists(out_dir)) output_target(results[i]);
  }
  return results;
}

/// Plans many scenarios on `threads` threads, one result JSON per file in `out_dir`.
int run_batch(const CommonArgs& args, const PlanOverrides& overrides, const std::string& out_dir, unsigned threads) {
  if (out_dir.empty()) throw Error("--out-dir: required when planning a directory or a list of scenarios");
  if (!args.out.empty() || !args.csv.empty() || !args.geojson.empty() || !args.plot.empty() || !args.ros_path.empty())
    throw Error("--out, --csv, --geojson, --ros-path and --plot plan one scenario; a batch writes to --out-dir");
  require_greater("--spacing", args.spacing_m, 0.0);
  std::vector<std::string> skipped;
  const std::vector<std::filesystem::path> files = batch_files(args.scenario, skipped);
  const std::vector<std::filesystem::path> results = batch_results(files, out_dir);
  std::filesystem::create_directories(out_dir);
  std::vector<int> codes(files.size(), exit_ok);
  std::vector<std::string> lines(files.size());
  const auto start = std::chrono::steady_clock::now();
  const unsigned workers = std::clamp<unsigned>(threads, 1u, static_cast<unsigned>(files.size()));
  detail::parallel_for(files.size(), workers, [&](std::size_t i) {
    const std::string name = files[i].filename().string();
    try {
      Scenario scenario = load_scenario(files[i]);
      overrides.apply(scenario.optimizer);
      const Outcome o = plan_scenario(scenario, frame_options(args));
      write_file_atomic(results[i], o.result(frame_options(args)).dump(2) + "\n");
      codes[i] = o.planned ? exit_ok : exit_infeasible;
      lines[i] = o.planned ? fmt::format("{}: planned, risk {:.4f}, {:.2f} ms{}", name, o.metrics.risk, o.runtime_ms,
                                         o.fallback.empty() ? "" : " (by the knot chain: the paper's planner found no path from its start state)")
                           : fmt::format("{}: no feasible path{}: {}", name,
                                         o.argument.empty() ? "" : " (proven; its argument is in the result)",
                                         fmt::join(o.reasons, "; "));
    } catch (const std::exception& e) {
      codes[i] = exit_error;
      lines[i] = one_line(fmt::format("{}: error: {}", name, e.what()));
    }
  });
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  for (const std::string& line : skipped) std::cerr << line << '\n';  // always: a scenario that was not planned
  for (std::size_t i = 0; i < files.size(); ++i)
    if (codes[i] != exit_ok || !args.quiet) std::cerr << lines[i] << '\n';
  log(args, fmt::format("{} scenarios on {} threads in {:.3f} s: {:.0f} plans/s{}", files.size(), workers, seconds,
                        files.size() / seconds, skipped.empty() ? "" : fmt::format("; {} skipped", skipped.size())));
  if (!skipped.empty()) codes.push_back(exit_error);
  return *std::max_element(codes.begin(), codes.end(), [](int a, int b) {
    const auto rank = [](int c) { return c == exit_error ? 2 : c == exit_infeasible ? 1 : 0; };
    return rank(a) < rank(b);
  });
}

int run_evaluate(const CommonArgs& args, const std::string& params_text) {
  Outputs outputs({args.scenario}, args.quiet);
  claim_outputs(outputs, args);
  Run run = load(args);
  const PlanningProblem& problem = run.scenario.problem;
  Evaluation evaluation;
  const Scenario& scenario = run.scenario;
  if (!needs_chain(problem)) {
    const AvoidanceParams params = parse_params(params_text);
    evaluation = Fitness(problem).evaluate(params);
    const std::vector<PathSample> samples = output_samples(path_of(problem, params), run.options);
    const ResultJson result = [&](const OutputOptions& opt) { return evaluation_to_json(scenario, params, evaluation, opt); };
    stage_outputs(outputs, run, result, &samples, evaluation.metrics.risk);
  } else {
    const ChainFitness fitness(problem);
    const ChainParams params = parse_chain_params(params_text, fitness);
    evaluation = fitness.evaluate(params);
    const std::vector<PathSample> samples = output_samples(fitness.chain(params), problem.road, run.options);
    const ResultJson result = [&](const OutputOptions& opt) { return chain_evaluation_to_json(scenario, params, evaluation, opt); };
    stage_outputs(outputs, run, result, &samples, evaluation.metrics.risk);
  }
  outputs.commit();

  std::string verdict = "feasible";
  if (!evaluation.feasible()) {
    std::vector<std::string> broken;
    for (const Violation& v : evaluation.violations) broken.push_back(v.describe());
    verdict = fmt::format("infeasible ({})", fmt::join(broken, "; "));
  }
  log(args, fmt::format("{}: evaluated, {}, {}", run.name, verdict, metrics_summary(problem, evaluation.metrics)));
  return exit_ok;
}

}  // namespace

Command add_plan(CLI::App& app) {
  struct Options {
    CommonArgs common;
    std::uint64_t seed = 0;
    double time_budget_ms = 0.0;
    std::string algorithm;
    std::string out_dir;
    unsigned threads = std::clamp(std::thread::hardware_concurrency(), 1u, max_threads);
  };
  auto o = std::make_shared<Options>();
  CLI::App* command = app.add_subcommand(
      "plan", "Plan the lowest-risk feasible avoidance path (SCENARIO may be a directory or a .list file)");
  add_common_options(*command, o->common);
  CLI::Option* seed =
      command->add_option("--seed", o->seed, "Random seed (overrides optimizer.seed)")->check(unsigned_integer());
  CLI::Option* budget =
      command->add_option("--time-budget-ms", o->time_budget_ms, "Anytime planning: best feasible path within this time")
          ->check(finite_number());
  CLI::Option* algorithm =
      command->add_option("--algorithm", o->algorithm, "fast (default planner) or iga (the paper's); overrides optimizer.algorithm")
          ->check(CLI::IsMember({"fast", "iga"}));
  command->add_option("--out-dir", o->out_dir, "Batch: write one result JSON per scenario here")
      ->check(file_name());
  CLI::Option* threads =
      command->add_option("--threads", o->threads, fmt::format("Batch: threads, [1, {}] (default: all cores)", max_threads))
          ->capture_default_str()
          ->check(CLI::Range(1u, max_threads));
  return {command, [o, seed, budget, algorithm, threads] {
            PlanOverrides overrides;
            if (seed->count()) overrides.seed = o->seed;
            if (budget->count()) overrides.time_budget_ms = o->time_budget_ms;
            if (algorithm->count()) overrides.algorithm = o->algorithm == "fast" ? Algorithm::fast : Algorithm::iga;
            const std::filesystem::path source = o->common.scenario;
            const bool batch = std::filesystem::is_directory(source) || source.extension() == ".list";
            if (!batch && !o->out_dir.empty()) {
              throw Error(fmt::format("--out-dir is for a batch (a directory or a .list file); {} is one scenario: use --out",
                                      o->common.scenario));
            }
            if (!batch && threads->count()) {
              throw Error(fmt::format("--threads is for a batch (a directory or a .list file); {} is one scenario, "
                                      "planned on one thread", o->common.scenario));
            }
            return batch ? run_batch(o->common, overrides, o->out_dir, o->threads) : run_plan(o->common, overrides);
          }};
}

Command add_evaluate(CLI::App& app) {
  auto args = std::make_shared<CommonArgs>();
  auto params = std::make_shared<std::string>();
  CLI::App* command = app.add_subcommand("evaluate", "Report on one given curve, feasible or not");
  add_common_options(*command, *args);
  command->add_option("--params", *params,
                      "The curve's free variables x1,x2,x3,x4,h (m, path frame); past several risks, the chain's: "
                      "each knot's offset, each segment's p1..p4, the exit length")
      ->required();
  return {command, [args, params] { return run_evaluate(*args, *params); }};
}

}  // namespace riskpath::cli
