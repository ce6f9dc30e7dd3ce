#pragma once
// riskpath, the library in one include: a scenario file gives a planning problem and the planner's
// settings; plan() gives the result, whose curve path_of() turns into the avoidance path; the
// result's JSON and the path's waypoints are what the CLI writes.
//
//   const riskpath::Scenario scenario = riskpath::load_scenario("scenario.yaml");   // io/scenario.hpp
//   const riskpath::PlanResult result = riskpath::plan(scenario.problem, scenario.optimizer);
//   if (result.status == riskpath::PlanStatus::planned) {                           // plan/planner.hpp
//     const riskpath::AvoidancePath path = riskpath::path_of(scenario.problem, result.params);
//     // path.sample(0.1): waypoints every 0.1 m; result.evaluation.metrics.risk: its risk
//   }
//
// Several risks, a road that bends or a risk with its own keep-out radius are the chain's
// (needs_chain): plan_chain(scenario.problem, scenario.optimizer) plans it, and
// output_samples(ChainFitness(problem).chain(result.params), problem.road, options) samples it.
//
// Errors are riskpath::Error (error.hpp), one line naming the field, its value and the bound.
// Angles are radians; to_deg and to_rad (units.hpp) convert at the edges.

#include "riskpath/error.hpp"
#include "riskpath/geometry/avoidance_path.hpp"
#include "riskpath/io/result_io.hpp"
#include "riskpath/io/scenario.hpp"
#include "riskpath/model/infeasibility.hpp"
#include "riskpath/model/problem.hpp"
#include "riskpath/plan/chain_planner.hpp"
#include "riskpath/plan/planner.hpp"
#include "riskpath/units.hpp"

namespace riskpath {

/// The library's version, "MAJOR.MINOR.PATCH" (what riskpathConfigVersion.cmake and riskpath.pc say).
const char* version();

}  // namespace riskpath
