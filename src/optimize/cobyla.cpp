#include "optimize/detail/cobyla.hpp"

#include <algorithm>
#include <cmath>
#include <array>
#include <limits>
#include <memory>
#include <tuple>

#include <nlopt.h>

#include "optimize/detail/cpu_limit.hpp"

namespace riskpath {
namespace detail {
namespace {

/// The box coordinate of COBYLA's y, and back (run_cobyla); measured from the nearer bound, so that
/// y at 0 or pi gives the bound itself, never one ulp past it.
double to_box(double y, double lower, double upper) {
  const double t = 0.5 * (1.0 - std::cos(y)), width = upper - lower;
  return t <= 0.5 ? lower + width * t : upper - width * (1.0 - t);
}
double from_box(double x, double lower, double upper) {
  if (!(upper > lower)) return 0.0;
  return std::acos(std::clamp(1.0 - 2.0 * (x - lower) / (upper - lower), -1.0, 1.0));
}

/// The last point COBYLA evaluated at, with its objective and constraint values.
struct Session {
  CobylaProblem* problem;
  const Bounds* bounds;
  std::vector<double> y;            // the last point evaluated, as COBYLA sees it
  std::vector<double> x;            // the same in the box
  double objective = 0.0;           // its objective
  std::vector<double> constraints;  // its constraint values

  bool started = false;  // COBYLA's first call is at the start, which run_cobyla evaluated

  void at(const double* point) {
    if (!started) {
      // NLopt rescales y by the steps and back, which may move it by an ulp: the start as COBYLA
      // sees it, so that its call for the constraints there finds it evaluated too.
      started = true;
      y.assign(point, point + y.size());
      return;
    }
    if (std::equal(point, point + y.size(), y.begin())) return;
    y.assign(point, point + y.size());
    for (std::size_t i = 0; i < y.size(); ++i) x[i] = to_box(y[i], bounds->lower[i], bounds->upper[i]);
    objective = problem->evaluate(x, constraints.data());
  }
};

double objective(unsigned, const double* x, double*, void* data) {
  const CallbackScope scope;
  auto& session = *static_cast<Session*>(data);
  session.at(x);
  return session.objective;
}

void constraints(unsigned m, double* c, unsigned, const double* x, double*, void* data) {
  const CallbackScope scope;
  auto& session = *static_cast<Session*>(data);
  session.at(x);
  std::copy(session.constraints.begin(), session.constraints.begin() + m, c);
}

struct Run {
  nlopt_opt opt;
  double* x;
  double value;
  nlopt_result status;
};

void optimize(void* data) {  // no destructors here: run_with_cpu_limit may jump out of it
  auto& run = *static_cast<Run*>(data);
  run.status = nlopt_optimize(run.opt, run.x, &run.value);
}

/// A score function as COBYLA sees it (cobyla_on_score), the best candidate kept in `result`.
class ScoreProblem : public CobylaProblem {
 public:
  ScoreProblem(const ScoreFunction& score, OptimizerResult& result, const MarginSet& margins)
      : CobylaProblem(static_cast<unsigned>(margins.count())), score_(score), result_(result) {
    std::size_t c = 0;
    for (std::size_t i = 0; i < margins.size(); ++i)
      if (margins[i]) followed_[c++] = i;
  }

  double evaluate(const std::vector<double>& x, double* constraints) override {
    const Score s = score_(x);
    ++result_.evaluations;
    if (result_.best.empty()) {
      worst_objective_ = 10.0 * std::abs(s.objective) + 1.0;
      result_.best = x, result_.best_score = s;
    } else if (better(s, result_.best_score)) {
      result_.best = x, result_.best_score = s;
    }
    for (unsigned c = 0; c < constraint_count(); ++c) constraints[c] = s.margins[followed_[c]];
    return s.violation >= 1.0 ? worst_objective_ : s.objective;
  }

 private:
  const ScoreFunction& score_;
  OptimizerResult& result_;
  double worst_objective_ = 0.0;  // stands in for the objective where the score has none (out of order)
  std::array<std::size_t, std::tuple_size_v<Margins>> followed_{};  // the margins COBYLA follows, in order
};

/// The largest of the followed margins as COBYLA's objective, no constraints (cobyla_to_feasible);
/// the best candidate by the score kept in `result`.
class SlackProblem : public CobylaProblem {
 public:
  SlackProblem(const ScoreFunction& score, OptimizerResult& result, const MarginSet& margins)
      : CobylaProblem(0), score_(score), result_(result), margins_(margins) {}

  double evaluate(const std::vector<double>& x, double*) override {
    const Score s = score_(x);
    ++result_.evaluations;
    if (result_.best.empty() || better(s, result_.best_score)) result_.best = x, result_.best_score = s;
    double largest = -std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < margins_.size(); ++i)
      if (margins_[i]) largest = std::max(largest, s.margins[i]);
    return std::isfinite(largest) ? largest : 1e6;
  }

 private:
  const ScoreFunction& score_;
  OptimizerResult& result_;
  MarginSet margins_;
};

}  // namespace

bool run_cobyla(CobylaProblem& problem, const Bounds& bounds, const std::vector<double>& start,
                const CobylaSettings& settings) {
  const auto n = static_cast<unsigned>(bounds.dimension());
  const unsigned m = problem.constraint_count();
  std::vector<double> y(n), step(n);
  for (unsigned i = 0; i < n; ++i) {
    y[i] = from_box(start[i], bounds.lower[i], bounds.upper[i]);
    const double width = bounds.upper[i] - bounds.lower[i];
    // dx/dy = width / 2 mid-box; at most 1 rad, where the map is still one-to-one (a narrow
    // corridor's h otherwise got steps of several periods).
    step[i] = width > 0.0 ? std::min(2.0 * settings.initial_step / width, 1.0) : 1.0;
  }
  Session session{&problem, &bounds, y, start, 0.0, std::vector<double>(m)};
  session.objective = problem.evaluate(start, session.constraints.data());
  // NLopt's C interface: one callback for all the constraints, no vector copies per call.
  const std::unique_ptr<nlopt_opt_s, decltype(&nlopt_destroy)> opt(nlopt_create(NLOPT_LN_COBYLA, n), nlopt_destroy);
  nlopt_set_min_objective(opt.get(), objective, &session);
  const std::vector<double> tolerance(m, 0.0);
  if (m > 0) nlopt_add_inequality_mconstraint(opt.get(), m, constraints, &session, tolerance.data());
  nlopt_set_maxeval(opt.get(), settings.max_evaluations);
  nlopt_set_xtol_rel(opt.get(), settings.xtol_rel);
  nlopt_set_initial_step(opt.get(), step.data());
  if (settings.max_time_ms > 0.0) nlopt_set_maxtime(opt.get(), settings.max_time_ms / 1000.0);
  // Roundoff-limited, forced or abandoned runs keep what the problem saw.
  Run run{opt.get(), y.data(), 0.0, NLOPT_FAILURE};
  // COBYLA's step between two evaluations costs about n^3 (its simplex) and n^2 m (its linear
  // models): the limit, set for the paper's five genes and 26 margins, grows with them, so that it
  // fires only where COBYLA spins, never in a long chain's honest step (nor inside its mallocs).
  const double dimension = std::max(1.0, n / 5.0), work = std::max(dimension * dimension * dimension, dimension * dimension * m / 26.0);
  const bool finished = settings.cpu_limit_ms > 0.0 ? run_with_cpu_limit(settings.cpu_limit_ms * work, optimize, &run)
                                                    : (optimize(&run), true);
  const nlopt_result status = run.status;
  return finished && (status == NLOPT_XTOL_REACHED || status == NLOPT_FTOL_REACHED || status == NLOPT_SUCCESS);
}

namespace {

/// COBYLA on `score` as the problem P sees it, the best candidate by the score returned.
template <class P>
OptimizerResult run_on(const ScoreFunction& score, const Bounds& bounds, const std::vector<double>& start,
                       const CobylaSettings& settings) {
  OptimizerResult result;
  P problem(score, result, settings.margins);
  result.converged = run_cobyla(problem, bounds, start, settings);
  return result;
}

}  // namespace

OptimizerResult cobyla_on_score(const ScoreFunction& score, const Bounds& bounds, const std::vector<double>& start,
                                const CobylaSettings& settings) {
  return run_on<ScoreProblem>(score, bounds, start, settings);
}

OptimizerResult cobyla_to_feasible(const ScoreFunction& score, const Bounds& bounds, const std::vector<double>& start,
                                   const CobylaSettings& settings) {
  return run_on<SlackProblem>(score, bounds, start, settings);
}

}  // namespace detail

}  // namespace riskpath
