#pragma once
// The planner past several risks (docs/model.md §12): a knot chain found by the default
// planner's search (samples, then successive-halving COBYLA and its polish) on ChainFitness, first
// with every segment symmetric about its middle, then with free shapes; confirmed by the exact
// report.

#include <string>
#include <vector>

#include "riskpath/model/chain_fitness.hpp"
#include "riskpath/plan/planner.hpp"
#include "riskpath/plan/settings.hpp"

namespace riskpath {

struct ChainPlanResult {
  PlanStatus status = PlanStatus::infeasible;
  /// The best candidate: the path when planned, else the closest one found (least violation).
  ChainParams params;
  Evaluation evaluation;      ///< its exact report
  OptimizerResult optimizer;  ///< evaluations, rounds
  double runtime_ms = 0.0;    ///< wall time, ms
  std::vector<std::string> reasons;  ///< the broken limits, one line each; empty when planned
  /// Where no path exists, proven (corridor_blocked_argument): the proof; else empty.
  std::string argument;
};

/// Throws Error where `settings` ask the paper's GA (Algorithm::iga) for a problem of the chain's
/// (needs_chain), which only the fast planner's search plans.
void require_planner_for(const PlanningProblem& problem, const OptimizerSettings& settings);

/// Whether the knot chain is to plan a one-risk problem where the paper's planner found no path:
/// from a start state off the global path (the paper's Q1 is parallel to the global path at the
/// risk's abscissa, x5 = x_risk, which a steep start heading may not reach in time; the chain's
/// first knot can lie beyond it), with the default planner (the paper's GA, asked for, stays the
/// paper's), and where start_state_argument does not prove that no path leaves that state.
bool chain_plans_instead(const PlanningProblem& problem, const OptimizerSettings& settings);

/// The settings of the paper's planner's attempt before the chain: where chain_plans_instead,
/// without the escalation's rounds (FastParams::escalate; the chain escalates itself before it
/// says no, docs/performance.md "Replanning from the avoidance curve"); otherwise `settings`.
OptimizerSettings settings_before_chain(const PlanningProblem& problem, const OptimizerSettings& settings);

/// Plans a chain past the problem's risks with the fast planner's settings (samples x the knots
/// + 1, starts, rounds, polish, seed). Throws Error on a malformed problem or settings.
ChainPlanResult plan_chain(const PlanningProblem& problem, const OptimizerSettings& settings);

}  // namespace riskpath
