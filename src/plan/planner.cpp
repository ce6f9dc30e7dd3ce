#include "riskpath/plan/planner.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>

#include "detail/random.hpp"
#include "plan/detail/archive.hpp"
#include "plan/detail/tighten.hpp"
#include "optimize/detail/iga.hpp"
#include "optimize/detail/multistart.hpp"
#include "riskpath/error.hpp"
#include "riskpath/model/infeasibility.hpp"
#include "riskpath/model/margins.hpp"
#include "riskpath/plan/budget.hpp"

namespace riskpath {

const char* to_string(PlanStatus status) {
  switch (status) {
    case PlanStatus::planned: return "ok";
    case PlanStatus::infeasible: return "infeasible";
  }
  return "?";
}

namespace {

using Clock = std::chrono::steady_clock;


double elapsed_ms(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

double remaining_ms(const OptimizerSettings& settings, Clock::time_point start) {
  if (settings.time_budget_ms <= 0.0) return 0.0;
  return std::max(1e-3, settings.time_budget_ms - elapsed_ms(start));
}

/// The radical inverse of i in `base`: the Halton sequence's coordinate, in [0, 1).
double radical_inverse(std::uint64_t i, unsigned base) {
  double digit = 1.0, value = 0.0;
  for (; i > 0; i /= base) {
    digit /= base;
    value += digit * static_cast<double>(i % base);
  }
  return value;
}

/// A sample of the gene box, with its point of the unit cube (for distances between samples).
struct Sample {
  std::array<double, 5> unit;
  std::vector<double> genes;
  Score score;
};

/// Halton points of the unit cube, shifted by a seeded random offset (mod 1), mapped onto genes
/// that keep Fit4's order: x2 = x0 + t1 (x5 - x0), x1 = x0 + t0 (x2 - x0), x3 = x0 + t2 (x5 - x0),
/// x4 = x3 + t3 (x5 - x3), h across the corridor, or across its left half where the problem is its
/// own mirror image (a path and its mirror have the same risk and limits). In a given corridor,
/// every 8th point has h on the corridor's edge nearer to it: where the corridor is tight the best
/// paths run along it, in a sliver that points inside it seldom hit.
class Sampler {
 public:
  Sampler(const Bounds& bounds, bool mirror_symmetric, bool corridor, std::uint64_t seed)
      : bounds_(bounds), h_lower_(mirror_symmetric ? 0.0 : bounds.lower[4]), corridor_(corridor) {
    detail::Random random(seed);
    for (double& s : shift_) s = random.uniform();
  }

  Sample operator()(std::uint64_t index) const {
    static constexpr unsigned bases[5] = {2, 3, 5, 7, 11};
    Sample s;
    for (std::size_t k = 0; k < 5; ++k) {
      const double t = radical_inverse(index + 1, bases[k]) + shift_[k];
      s.unit[k] = t >= 1.0 ? t - 1.0 : t;
    }
    const double x0 = bounds_.lower[0], x5 = bounds_.upper[0];
    const double x2 = x0 + s.unit[1] * (x5 - x0), x3 = x0 + s.unit[2] * (x5 - x0);
    double h = h_lower_ + s.unit[4] * (bounds_.upper[4] - h_lower_);
    if (corridor_ && index % 8 == 7) h = s.unit[4] >= 0.5 || h_lower_ == 0.0 ? bounds_.upper[4] : h_lower_;
    s.genes = {x0 + s.unit[0] * (x2 - x0), x2, x3, x3 + s.unit[3] * (x5 - x3), h};
    return s;
  }

 private:
  const Bounds& bounds_;
  double h_lower_;
  bool corridor_;
  std::array<double, 5> shift_{};
};

/// The best `count` samples (Deb's rule), at least `spacing` apart in the unit cube from each
/// other and from `taken`; where the corridor leaves room on both sides of the risk (h above and
/// below `risk_h`, the risk's offset), the best of each side first, so that both ways past it are
/// searched even where the best samples all pass it on one side. `samples` comes back sorted.
std::vector<std::vector<double>> distinct_best(std::vector<Sample>& samples, std::size_t count, double risk_h,
                                               bool both_sides, std::vector<std::array<double, 5>>& taken) {
  constexpr double spacing = 0.15;
  std::stable_sort(samples.begin(), samples.end(), [](const Sample& a, const Sample& b) { return better(a.score, b.score); });
  std::vector<std::vector<double>> starts;
  const auto take = [&](std::size_t quota, auto on_side) {
    for (std::size_t chosen = 0; const Sample& s : samples) {
      if (chosen == quota) break;
      if (!on_side(s.genes[4])) continue;
      const bool apart = std::all_of(taken.begin(), taken.end(), [&](const std::array<double, 5>& t) {
        double d2 = 0.0;
        for (std::size_t k = 0; k < 5; ++k) d2 += (s.unit[k] - t[k]) * (s.unit[k] - t[k]);
        return d2 >= spacing * spacing;
      });
      if (!apart) continue;
      taken.push_back(s.unit);
      starts.push_back(s.genes);
      ++chosen;
    }
  };
  if (both_sides && count >= 2) {
    take(1, [&](double h) { return h >= risk_h; });
    take(1, [&](double h) { return h < risk_h; });
  }
  take(count - starts.size(), [](double) { return true; });
  return starts;
}

/// Where a round found nothing feasible: the search towards feasibility, following the five
/// limits' margins (detail::restore_feasibility).
void restore_feasibility(const ScoreFunction& score, const Bounds& bounds, const MultistartParams& local,
                         bool steer_limit, OptimizerResult& result) {
  detail::restore_feasibility(score, bounds, local, followed_margins(steer_limit, true), detail::restore_evaluations, result);
}

bool mirror_symmetric(const PlanningProblem& problem) {
  return single_risk(problem).position.y == 0.0 && (!problem.corridor || problem.corridor->left_m == problem.corridor->right_m) &&
         problem.start_state.on_global_path();
}

/// The default planner: samples, then run_multistart from the best distinct ones; where no
/// candidate is feasible, rounds of 4x more samples and 2x more starts within `fast`'s escalation
/// budget (or the time budget).
OptimizerResult run_fast(const PlanningProblem& problem, const ScoreFunction& score, const Bounds& bounds,
                         const OptimizerSettings& settings, const FastParams& fast, Clock::time_point start) {
  std::atomic<std::int64_t> used{0};  // (the local searches may run side by side)
  const ScoreFunction counted = [&score, &used](const std::vector<double>& genes) {
    ++used;
    return score(genes);
  };
  const double span = bounds.upper[0] - bounds.lower[0];
  MultistartParams local = fast.local;
  local.first_step = fast.local_step_share * span;
  local.polish_step = fast.polish_step_share * span;
  const bool steer_limit = problem.vehicle.max_steer_rate_rad_s.has_value();
  local.margins = local.round_margins = followed_margins(steer_limit, false);
  local.threads = settings.threads;
  const bool symmetric = mirror_symmetric(problem);
  const Sampler sampler(bounds, symmetric, problem.corridor.has_value(), settings.iga.seed);
  // (Mirror-symmetric: the samples' h lies on one side of the risk, h >= 0.)
  const double risk_h = single_risk(problem).position.y;
  const bool both_sides = !symmetric && bounds.upper[4] > risk_h && bounds.lower[4] < risk_h;
  // Which side of the risk a candidate passes, where both are open: the normal round's last round
  // runs the best of each (not the escalation's, which seeks any feasible path).
  GroupFunction side;
  if (both_sides && fast.last_round_both_sides)
    side = [risk_h](const std::vector<double>& genes) { return genes[4] >= risk_h ? 1 : 0; };

  OptimizerResult result;
  std::vector<Sample> samples;
  std::vector<std::array<double, 5>> taken;
  std::vector<double> restored_from;  // where the last search towards feasibility began
  std::uint64_t sampled = 0;
  FastParams round = fast;  // this round's samples (in all), starts and first-round evaluations
  bool escalating = false;
  while (true) {
    for (; sampled < static_cast<std::uint64_t>(round.samples); ++sampled) {
      Sample s = sampler(sampled);
      s.score = counted(s.genes);
      samples.push_back(std::move(s));
    }
    const std::vector<std::vector<double>> starts =
        distinct_best(samples, static_cast<std::size_t>(round.starts), risk_h, both_sides, taken);
    if (!starts.empty()) {
      local.first_evaluations = round.local.first_evaluations;
      local.max_time_ms = remaining_ms(settings, start);
      const OptimizerResult run =
          detail::multistart(counted, bounds, starts, local, escalating ? GroupFunction{} : side);
      result.history.insert(result.history.end(), run.history.begin(), run.history.end());
      result.generations += run.generations;
      result.converged = run.converged;
      if (result.best.empty() || better(run.best_score, result.best_score)) {
        result.best = run.best;
        result.best_score = run.best_score;
      }
    }
    if (!result.best_score.feasible() && result.converged && !result.best.empty() && fast.escalation_evaluations > 0 &&
        result.best != restored_from) {  // (from the same point it would fail the same way)
      restored_from = result.best;
      local.max_time_ms = remaining_ms(settings, start);
      restore_feasibility(counted, bounds, local, steer_limit, result);
      if (settings.time_budget_ms > 0.0 && elapsed_ms(start) >= settings.time_budget_ms) result.converged = false;
    }
    if (result.best_score.feasible() || !result.converged || !fast.escalate) break;
    // Escalation: 4x the samples and 2x the starts a round, each start with twice the normal
    // evaluations (a thin feasible sliver takes more steps to reach), within what is left of the
    // escalation budget.
    escalating = true;
    const int sampled_before = round.samples;
    round.samples *= 4, round.starts *= 2, round.local.first_evaluations = 2 * fast.local.first_evaluations;
    // Where nothing feasible is known yet, the rounds follow the five limits' margins only, not the
    // windows (which serve the optimum's ridge, in the polish): each COBYLA step costs half as much,
    // and an infeasible verdict comes within its time.
    local.round_margins = followed_margins(steer_limit, true);
    const double next = fast_evaluation_count(round) - sampled_before;
    if (static_cast<double>(used) - fast_evaluation_count(fast) + next > fast.escalation_evaluations) break;
  }
  result.evaluations = used.load();
  if (result.best.empty()) {  // every sample taken, none left to start from: the best sample
    const auto best = std::min_element(samples.begin(), samples.end(), [](const Sample& a, const Sample& b) { return better(a.score, b.score); });
    result.best = best->genes;
    result.best_score = best->score;
  }
  return result;
}

}  // namespace

namespace {

/// `problem` with each limit the exact report says `e` breaks tightened by the excess (1e-6 more).
PlanningProblem tightened(const PlanningProblem& problem, const PlanningProblem& original, const Evaluation& e) {
  PlanningProblem p = problem;
  const PathMetrics& m = e.metrics;
  detail::tighten_vehicle(p.vehicle, original.vehicle, m);
  if (!(m.min_distance_m > original.vehicle.radius_m))
    p.vehicle.radius_m *= std::max(1.0 + 1e-9, original.vehicle.radius_m / m.min_distance_m * (1.0 + 1e-6));
  return p;
}

/// Where the exact report rejects what the fast score passed (a limit broken between the scorer's
/// samples), polishes again against limits tightened by the excess, up to four times, until the
/// exact report accepts. Each round tightens by the first excess again, so the margin grows
/// geometrically, and by the last round's excess too, where the polish pressed further into the
/// scorer's error than the first excess. A polish that ends with nothing feasible under the
/// tightened limits searches towards feasibility (restore_feasibility). Returns whether it did;
/// `result` changes only then (and its evaluation count).
bool back_off(const PlanningProblem& problem, const Fitness& fitness, const OptimizerSettings& settings,
              PlanResult& result) {
  PlanningProblem tight = problem;
  std::vector<double> from = Fitness::to_genes(result.params);
  MultistartParams polish = settings.fast.local;
  const double span = fitness.bounds().upper[0] - fitness.bounds().lower[0];
  polish.first_evaluations = std::max(6, polish.polish_evaluations);
  polish.margins = polish.round_margins = followed_margins(problem.vehicle.max_steer_rate_rad_s.has_value(), false);
  polish.first_step = polish.polish_step = settings.fast.polish_step_share * span;
  Evaluation last = result.evaluation;  // the exact report of the last round's answer
  for (int round = 0; round < 4; ++round) {
    try {
      tight = tightened(tight, problem, result.evaluation);
      if (round > 0) tight = tightened(tight, problem, last);
      const Fitness strict(tight);
      const ScoreFunction score = [&](const std::vector<double>& genes) { return strict.score(genes); };
      OptimizerResult run = detail::multistart(score, fitness.bounds(), {from}, polish);
      if (!run.best_score.feasible() && settings.fast.escalation_evaluations > 0)  // (none within a fixed budget)
        restore_feasibility(score, fitness.bounds(), polish, tight.vehicle.max_steer_rate_rad_s.has_value(), run);
      result.optimizer.evaluations += run.evaluations;
      if (!run.best_score.feasible()) return false;
      from = run.best;
    } catch (const Error&) {
      return false;  // the tightened problem is no longer valid: leave it there
    }
    const Evaluation e = fitness.evaluate(Fitness::to_params(from));
    if (e.feasible()) {
      result.params = Fitness::to_params(from);
      result.evaluation = e;
      return true;
    }
    last = e;
  }
  return false;
}

}  // namespace

PlanResult plan(const PlanningProblem& problem, const OptimizerSettings& settings) {
  validate(settings);
  const Fitness fitness(problem);
  const std::optional<std::string> argument = infeasibility_argument(problem);
  const auto start = Clock::now();
  detail::Archive archive;
  const ScoreFunction score = [&fitness, &archive](const std::vector<double>& genes) {
    const Score s = fitness.score(genes);
    archive.offer(genes, s);
    return s;
  };
  PlanResult result;
  switch (settings.algorithm) {
    case Algorithm::fast: {
      // Where no path exists, proven, the normal search still finds the closest candidate; no
      // escalation looks for a path that is not there.
      FastParams fast = settings.fast;
      if (argument) fast.escalation_evaluations = 0;
      result.optimizer = run_fast(problem, score, fitness.bounds(), settings, fast, start);
      break;
    }
    case Algorithm::iga: {
      IgaParams iga = settings.iga;
      iga.time_budget_ms = settings.time_budget_ms;
      result.optimizer = detail::iga(score, fitness.bounds(), iga);
      break;
    }
  }
  // The exact report decides: the optimiser's best, or failing that the next archived candidate;
  // the default planner then backs off from limits the fast score missed.
  result.params = Fitness::to_params(result.optimizer.best);
  result.evaluation = fitness.evaluate(result.params);
  const Evaluation first = result.evaluation;
  const AvoidanceParams first_params = result.params;
  for (const auto& [genes, risk] : archive.entries()) {
    if (result.evaluation.feasible()) break;
    const Evaluation e = fitness.evaluate(Fitness::to_params(genes));
    if (e.feasible()) {
      result.params = Fitness::to_params(genes);
      result.evaluation = e;
    }
  }
  if (!result.evaluation.feasible() && result.optimizer.best_score.feasible() && settings.algorithm == Algorithm::fast) {
    result.params = first_params, result.evaluation = first;
    back_off(problem, fitness, settings, result);  // changes the result only where it succeeds
  }
  result.runtime_ms = elapsed_ms(start);
  result.converged = result.optimizer.converged;
  result.status = result.evaluation.feasible() ? PlanStatus::planned : PlanStatus::infeasible;
  for (const Violation& v : result.evaluation.violations) result.reasons.push_back(v.describe());
  if (result.status == PlanStatus::infeasible && argument) result.argument = *argument;
  return result;
}

}  // namespace riskpath
