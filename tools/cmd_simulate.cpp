// riskpath simulate: the closed loop of paper Figure 2 (detect, plan, follow, replan, rejoin)
// driven by a kinematic bicycle with a pure-pursuit tracker; writes the trace JSON, a CSV and a figure.

#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include <fmt/format.h>

#include "cli.hpp"
#include "outputs.hpp"
#include "riskpath/error.hpp"
#include "riskpath/io/scenario.hpp"
#include "riskpath/io/simulation_io.hpp"
#include "riskpath/units.hpp"

namespace riskpath::cli {
namespace {

struct SimulateArgs {
  std::string scenario;
  std::string out;
  std::string csv;
  std::string plot;
  std::string curvature_model;
  bool quiet = false;
};

/// "rejoined; 1 plan (612.3 ms max); min distance 2.81 m > R_V 2.70 m (clear); ...", one line.
std::string summary_line(const Scenario& scenario, const SimulationResult& result) {
  const SimulationSummary& s = result.summary;
  const bool several = scenario.problem.risks.size() > 1;
  const std::string circle = several ? fmt::format("risk {}'s keep-out", s.closest_risk)
                                     : scenario.problem.risks.front().radius_m ? "its keep-out" : "R_V";
  std::string line = fmt::format(
      "{}; {} plan{} ({:.1f} ms max); min distance {:.3f} m {} {} {:.2f} m ({}); max cross-track {:.3f} m; "
      "max steer {:.1f} deg; max lateral accel {:.2f} of {:.2f} m/s^2",
      to_string(s.outcome), s.plans_made, s.plans_made == 1 ? "" : "s", s.max_planning_ms, s.min_distance_m,
      s.clear ? ">" : "<=", circle, s.closest_keep_out_m, s.clear ? "clear" : (several ? "NOT clear of it" : "NOT clear"), s.max_cross_track_m,
      to_deg(s.max_steer_rad), s.max_lateral_accel_mps2, s.lateral_accel_limit_mps2);
  if (!s.within_lateral_accel_limit) line += fmt::format(" (exceeded by {:.2f})", s.lateral_accel_excess_mps2);
  if (s.settled_after_m) line += fmt::format("; back on the global path {:.2f} m after the path's end", *s.settled_after_m);
  for (const ReplanRecord& r : result.plans)
    if (r.action == ReplanAction::stop) line += fmt::format("; emergency stop at t = {:.2f} s: {}", r.t_s, r.reason);
  if (s.outcome == Outcome::cut_off) {
    line += fmt::format("; cut off: simulation.duration_s = {} s ran out before the run's end (past the risk by run_out_m)",
                        scenario.simulation.duration_s);
  }
  return line;
}

int run_simulate(const SimulateArgs& args) {
  Outputs outputs({args.scenario}, args.quiet);
  outputs.claim_result("--out", args.out);
  outputs.claim("--csv", args.csv);
  outputs.claim("--plot", args.plot, OutputKind::figure);
  Scenario scenario = load_scenario(args.scenario);
  const std::string name = std::filesystem::path(args.scenario).filename().string();
  if (!args.curvature_model.empty()) {
    if (args.curvature_model == to_string(CurvatureModel::paper)) {
      scenario.problem.vehicle.curvature_model = CurvatureModel::paper;
    } else {
      scenario.problem.vehicle.curvature_model = CurvatureModel::lateral_accel;
    }
  }
  log(args.quiet, fmt::format("{}: simulating {} s steps, sensor range {}, {} risk update{}", name,
                              scenario.simulation.dt_s,
                              scenario.sensor.range_m ? fmt::format("{} m", *scenario.sensor.range_m)
                                                      : std::string(scenario.problem.risks.size() > 1 ? "= distance to the nearest risk" : "= distance to the risk"),
                              scenario.risk_updates.size(), scenario.risk_updates.size() == 1 ? "" : "s"));
  const SimulationResult result = simulate(simulation_setup(scenario));
  const std::string json_text = simulation_to_json(scenario, result).dump(1) + "\n";

  outputs.stage("--out", json_text);
  if (outputs.has("--csv")) outputs.stage("--csv", trace_csv(scenario, result));
  if (outputs.has("--plot")) outputs.stage_figure("--plot", json_text, name);
  outputs.commit();
  const Outcome outcome = result.summary.outcome;
  const bool ok = outcome == Outcome::rejoined || outcome == Outcome::stayed_on_global;
  // Exit 2 says why in one line even with -q, as plan's "no feasible path" does.
  if (ok) log(args.quiet, fmt::format("{}: {}", name, summary_line(scenario, result)));
  else std::cerr << fmt::format("riskpath: {}: {}\n", name, summary_line(scenario, result));
  return ok ? exit_ok : exit_infeasible;
}

}  // namespace

Command add_simulate(CLI::App& app) {
  auto args = std::make_shared<SimulateArgs>();
  CLI::App* command = app.add_subcommand(
      "simulate", "Drive the loop of paper Figure 2: detect, plan, follow, replan, rejoin (bicycle model, pure pursuit)");
  command->add_option("scenario", args->scenario, "Scenario file (YAML or JSON)")->required();
  command->add_option("--out", args->out, "Write the trace JSON to this file instead of stdout")
      ->check(file_name());
  command->add_option("--csv", args->csv, "Write the time trace as CSV to this file")
      ->check(file_name());
  command->add_option("--plot", args->plot, "Draw the trace (plan view, cross-track error, steering) to this .png/.svg/.pdf")
      ->check(file_name());
  command->add_option("--curvature-model", args->curvature_model, "Override vehicle.curvature_model")
      ->check(CLI::IsMember({to_string(CurvatureModel::lateral_accel), to_string(CurvatureModel::paper)}));
  command->add_flag("-q,--quiet", args->quiet,
                    "No progress or summary on stderr (errors, and the one line of an exit-2 outcome, still go there)");
  return {command, [args] { return run_simulate(*args); }};
}

}  // namespace riskpath::cli
