// Replanning from the avoidance curve (issue #15; docs/performance.md, "Replanning from the
// avoidance curve"): each one-risk scenario of a suite that starts on the global path is planned
// (default planner, seed 1), then replanned from the vehicle's state at u = 0.25, 0.5 and 0.75 of
// that plan's Q1, with the same risk and vehicle, so that the rest of its own path is a feasible
// answer. Each replan runs as `riskpath plan` and `simulate` run it: the paper's planner
// (settings_before_chain), then the knot chain where chain_plans_instead says so. Prints how many
// each planned, each replan that found no path (with its first reason), and the time per replan
// (both planners' together).
//
// Run: build/riskpath_replan_sweep [--steer-rate-deg-s RATE] bench/suite/*.yaml
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <vector>

#include "riskpath/riskpath.hpp"
#include "bench_stats.hpp"

namespace {

using namespace riskpath;

constexpr double replan_at_u[] = {0.25, 0.5, 0.75};  // along the first plan's Q1

struct Tally {
  int tried = 0, by_paper = 0, by_chain = 0, none = 0;
  std::vector<double> times_ms;
};

/// `problem` replanned from Q1 of `path` at u: the start moved to the state's abscissa.
PlanningProblem from_state(const PlanningProblem& problem, const AvoidancePath& path, double u) {
  const BezierCurve& q1 = path.first();
  const Vec2 at = q1.point(u);
  PlanningProblem replan = problem;
  replan.risks.front().position.x -= at.x;
  replan.start_state = {at.y, q1.heading(u), q1.curvature(u)};
  return replan;
}

void replan(const PlanningProblem& problem, const OptimizerSettings& settings, const std::string& name, double u,
            Tally& tally) {
  ++tally.tried;
  const PlanResult paper = plan(problem, settings_before_chain(problem, settings));
  double ms = paper.runtime_ms;
  bool planned = paper.status == PlanStatus::planned;
  std::string reason = paper.reasons.empty() ? "" : paper.reasons.front();
  if (planned) {
    ++tally.by_paper;
  } else if (chain_plans_instead(problem, settings)) {
    const ChainPlanResult chain = plan_chain(problem, settings);
    ms += chain.runtime_ms;
    planned = chain.status == PlanStatus::planned;
    tally.by_chain += planned;
    if (!chain.reasons.empty()) reason = chain.reasons.front();
  }
  tally.times_ms.push_back(ms);
  if (planned) return;
  ++tally.none;
  std::printf("no path: %s from u = %.2f: %s\n", name.c_str(), u, reason.c_str());
}

/// Each replan of one scenario file: its first plan from the global path, then from its Q1.
void sweep(const std::string& file, double steer_rate_deg_s, const OptimizerSettings& settings, Tally& tally) {
  PlanningProblem problem = load_scenario(file).problem;
  if (needs_chain(problem) || !problem.start_state.on_global_path()) return;
  if (steer_rate_deg_s > 0.0) problem.vehicle.max_steer_rate_rad_s = to_rad(steer_rate_deg_s);
  const PlanResult first = plan(problem, settings);
  if (first.status != PlanStatus::planned) return;
  const AvoidancePath path = path_of(problem, first.params);
  const std::string name = file.substr(file.rfind('/') + 1);
  for (const double u : replan_at_u) {
    const PlanningProblem from = from_state(problem, path, u);
    try {
      validate(from);
    } catch (const Error&) {
      continue;  // (the state too close to the risk to plan for: the loop's case, not a replan)
    }
    replan(from, settings, name, u, tally);
  }
}

void report(const Tally& tally) {
  std::printf("%d replans: %d by the paper's planner, %d by the knot chain, %d no path", tally.tried, tally.by_paper,
              tally.by_chain, tally.none);
  const std::vector<double>& t = tally.times_ms;
  if (!t.empty())
    std::printf("; time per replan median %.2f, p90 %.1f, p99 %.1f, max %.1f ms", cli::percentile(t, 0.5),
                cli::percentile(t, 0.9), cli::percentile(t, 0.99), cli::percentile(t, 1.0));
  std::printf("\n");
}

}  // namespace

int main(int argc, char** argv) {
  double steer_rate_deg_s = 0.0;  // 0: as each scenario says
  std::vector<std::string> files;
  for (int a = 1; a < argc; ++a) {
    const std::string arg = argv[a];
    if (arg == "--steer-rate-deg-s" && a + 1 < argc) steer_rate_deg_s = std::atof(argv[++a]);
    else files.push_back(arg);
  }
  Tally tally;
  OptimizerSettings settings;
  settings.iga.seed = 1;
  for (const std::string& file : files) {
    try {
      sweep(file, steer_rate_deg_s, settings, tally);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "riskpath_replan_sweep: %s: %s\n", file.c_str(), e.what());
      return 1;
    }
  }
  report(tally);
  return 0;
}
