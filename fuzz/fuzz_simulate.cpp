// libFuzzer target: the closed loop (`riskpath simulate`, issue #13) on arbitrary scenario bytes,
// its simulation, sensor and risk_updates sections included. parse_scenario and simulate must
// return or throw riskpath::Error; any other exception, a crash, a sanitizer report or a hang is
// a bug. The caps must hold: at most max_simulation_steps trace rows (plus the first) and
// max_risk_updates updates; the summary holds finite numbers; the trace JSON and CSV are built.
// The planner's own settings are shrunk (population 8, 4 generations, 20 COBYLA evaluations, a
// 20 ms budget a plan; at most 3 risks and 20 updates), so that time goes to the loop, not to
// planning (fuzz_evaluate covers the planner's numbers).

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "fuzz_support.hpp"
#include "riskpath/error.hpp"
#include "riskpath/io/scenario.hpp"
#include "riskpath/sim/simulation.hpp"
#include "riskpath/io/simulation_io.hpp"

namespace {

void require(bool ok, const char* what) { fuzz::require(ok, "fuzz_simulate", what); }

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::optional<riskpath::Scenario> parsed = fuzz::parse(data, size);
  if (!parsed) return 0;  // the one documented failure
  riskpath::Scenario& s = *parsed;
  require(s.risk_updates.size() <= riskpath::max_risk_updates, "more risk updates than the cap");
  require(s.simulation.duration_s / s.simulation.dt_s <= riskpath::max_simulation_steps, "more steps than the cap");
  riskpath::OptimizerSettings& o = s.optimizer;
  // Small budgets: the loop is under test, not the optimiser.
  o.iga.population = 8;
  o.iga.generations = 4;
  o.fast.samples = 16;
  o.fast.starts = 2;
  o.fast.local.first_evaluations = 10;
  o.fast.local.polish_evaluations = 10;
  o.fast.escalation_evaluations = 0;
  // Past several risks or along a bend each plan is the knot chain's, 10-1000 times the paper
  // planner's work, and a replan off the global path may run both: at most 3 risks, 20 updates,
  // and 20 ms a plan there (the caps themselves are checked above, on what was parsed).
  if (s.problem.risks.size() > 3) return 0;
  if (s.risk_updates.size() > 20) s.risk_updates.resize(20);
  o.time_budget_ms = 20.0;
  riskpath::SimulationResult result;
  try {
    result = riskpath::simulate(simulation_setup(s));
  } catch (const riskpath::Error&) {
    return 0;
  }
  require(!result.trace.empty(), "an empty trace");
  require(static_cast<double>(result.trace.size()) <= riskpath::max_simulation_steps + 2.0, "a trace longer than the cap");
  const riskpath::SimulationSummary& m = result.summary;
  for (double v : {m.min_distance_m, m.max_cross_track_m, m.max_steer_rad, m.max_lateral_accel_mps2, m.end_t_s})
    require(std::isfinite(v), "a non-finite summary number");
  require(m.end_t_s <= s.simulation.duration_s + s.simulation.dt_s, "the run outlasted duration_s");
  try {
    (void)riskpath::simulation_to_json(s, result).dump();
    (void)riskpath::trace_csv(s, result);
  } catch (const riskpath::Error&) {
    require(false, "the trace of a finished run cannot be written");
  }
  return 0;
}
