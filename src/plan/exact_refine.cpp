#include "riskpath/plan/exact_refine.hpp"

#include <cmath>
#include <limits>
#include <vector>

#include "optimize/detail/cobyla.hpp"
#include "riskpath/error.hpp"

namespace riskpath {
namespace {

constexpr double large = 1e6;  // stands in for non-finite constraint values

double finite_or_large(double v) { return std::isfinite(v) ? v : large; }

/// The exact report as COBYLA sees it, keeping the best feasible point seen.
class ExactProblem : public detail::CobylaProblem {
 public:
  /// Seven constraints: the order, curvature, heading and clearance; an eighth, the steering
  /// rate, where the vehicle has that limit.
  explicit ExactProblem(const Fitness& fitness)
      : CobylaProblem(fitness.problem().vehicle.max_steer_rate_rad_s ? 8 : 7), fitness_(fitness) {}

  double evaluate(const std::vector<double>& x, double* c) override {
    const Evaluation e = fitness_.evaluate(Fitness::to_params(x));
    ++evaluations;
    if (evaluations == 1 && !e.feasible()) throw Error("refine_exact: the start must be feasible");
    if (e.feasible() && e.metrics.risk < best_risk) {
      best_risk = e.metrics.risk;
      best = Fitness::to_params(x);
    }
    const PathMetrics& m = e.metrics;
    const PathAnchor a = fitness_.anchor();
    const double scale = a.x_mirror - a.x_start;
    c[0] = -(x[0] - a.x_start) / scale;
    c[1] = -(x[1] - x[0]) / scale;
    c[2] = -(x[3] - x[2]) / scale;
    c[3] = -(a.x_mirror - x[3]) / scale;
    c[4] = finite_or_large(m.max_curvature / fitness_.max_curvature() - 1.0);
    c[5] = finite_or_large(m.max_heading_rad / fitness_.problem().vehicle.max_heading_rad - 1.0);
    c[6] = finite_or_large(1.0 - m.min_distance_m / fitness_.problem().vehicle.radius_m);
    if (const auto& rate = fitness_.problem().vehicle.max_steer_rate_rad_s)
      c[7] = finite_or_large(m.max_steer_rate_rad_s / *rate - 1.0);
    return finite_or_large(m.risk);
  }

  std::int64_t evaluations = 0;
  AvoidanceParams best;
  double best_risk = std::numeric_limits<double>::infinity();

 private:
  const Fitness& fitness_;
};

}  // namespace

AvoidanceParams refine_exact(const Fitness& fitness, const AvoidanceParams& start, int max_evaluations,
                             std::int64_t& evaluations) {
  ExactProblem problem(fitness);
  detail::CobylaSettings settings;
  settings.max_evaluations = max_evaluations;
  settings.initial_step = 0.05;
  settings.xtol_rel = 1e-12;
  detail::run_cobyla(problem, fitness.bounds(), Fitness::to_genes(start), settings);
  evaluations += problem.evaluations;
  return problem.best;
}

}  // namespace riskpath
