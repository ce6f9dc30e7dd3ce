#include "riskpath/plan/cubic_baseline.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <fmt/format.h>

#include "detail/random.hpp"
#include "riskpath/error.hpp"
#include "riskpath/model/risk_field.hpp"
#include "riskpath/model/vehicle.hpp"

namespace riskpath {
namespace {

using detail::Random;

struct Individual {
  std::vector<double> genes;
  double cost = 0.0;
};

double end_x(const PlanningProblem& problem) { return 2.0 * single_risk(problem).position.x; }

}  // namespace

void validate(const CubicGaParams& p) {
  const auto in_range = require_in_range;
  in_range("cubic.pieces", p.pieces, 2, 8);
  in_range("cubic.population", p.population, 4, 100000);
  in_range("cubic.generations", p.generations, 1, 1000000);
  in_range("cubic.elite", p.elite, 1, p.population - 2);
  in_range("cubic.crossover_rate", p.crossover_rate, 0.0, 1.0);
  in_range("cubic.mutation_rate", p.mutation_rate, 0.0, 1.0);
  require_greater("cubic.mutation_scale", p.mutation_scale, 0.0);
  require_at_least("cubic.collision_penalty", p.collision_penalty, 0.0);
}

std::int64_t cubic_ga_evaluations(const CubicGaParams& p) {
  return p.population + static_cast<std::int64_t>(p.generations) * (p.population - p.elite);
}

Bounds cubic_bounds(const PlanningProblem& problem, int pieces) {
  const Bounds b = gene_bounds(problem);  // x0 = b.lower[0]; h's corridor = b.lower[4], b.upper[4]
  const double x0 = b.lower[0];
  const double x_end = end_x(problem);
  Bounds out;
  out.lower.push_back(x0);
  out.upper.push_back(x_end);
  for (int i = 0; i < 2 * (pieces - 1); ++i) {
    out.lower.insert(out.lower.end(), {x0, b.lower[4]});
    out.upper.insert(out.upper.end(), {x_end, b.upper[4]});
  }
  out.lower.push_back(x0);
  out.upper.push_back(x_end);
  return out;
}

std::vector<BezierCurve> cubic_path(const PlanningProblem& problem, const std::vector<double>& genes, int pieces) {
  const std::size_t n = static_cast<std::size_t>(pieces);
  if (pieces < 2 || genes.size() != 2 + 4 * (n - 1)) {
    throw Error(fmt::format("cubic path: {} pieces need {} genes, {} given", pieces, 2 + 4 * (n - 1), genes.size()));
  }
  // C[0] = start, C[1..2n] free, C[2n+1] = end.
  std::vector<Vec2> c;
  c.push_back({0.0, 0.0});
  c.push_back({genes[0], 0.0});
  for (std::size_t i = 1; i + 1 < genes.size(); i += 2) c.push_back({genes[i], genes[i + 1]});
  c.push_back({genes.back(), 0.0});
  c.push_back({end_x(problem), 0.0});
  const auto mid = [](Vec2 a, Vec2 b) { return 0.5 * (a + b); };
  std::vector<BezierCurve> out;
  out.reserve(n);
  for (std::size_t i = 1; i <= n; ++i) {
    const Vec2 a = c[2 * i - 1];
    const Vec2 b = c[2 * i];
    const Vec2 from = i == 1 ? c[0] : mid(c[2 * i - 2], a);
    const Vec2 to = i == n ? c[2 * n + 1] : mid(b, c[2 * i + 1]);
    out.emplace_back(std::vector<Vec2>{from, a, b, to});
  }
  return out;
}

CubicPathMetrics cubic_metrics(const PlanningProblem& problem, const std::vector<BezierCurve>& pieces) {
  const RiskField field(single_risk(problem), problem.vehicle.radius_m, problem.risk_distance);
  CubicPathMetrics m;
  m.min_distance_m = std::numeric_limits<double>::infinity();
  for (const BezierCurve& q : pieces) {
    m.risk += field.path_risk(q);
    m.length_m += q.arc_length();
    m.max_curvature = std::max(m.max_curvature, q.max_abs_curvature().value);
    m.max_heading_rad = std::max(m.max_heading_rad, q.max_abs_heading().value);
    m.min_distance_m = std::min(m.min_distance_m, q.min_distance_to(single_risk(problem).position).value);
  }
  m.collision_free = m.min_distance_m > problem.vehicle.radius_m;
  m.within_limits = m.collision_free && m.max_curvature <= max_curvature(problem.vehicle) &&
                    m.max_heading_rad <= problem.vehicle.max_heading_rad;
  return m;
}

CubicGaResult run_cubic_ga(const PlanningProblem& problem, const CubicGaParams& params) {
  validate(params);
  validate(problem);
  const Bounds bounds = cubic_bounds(problem, params.pieces);
  const std::size_t dim = bounds.dimension();
  const auto n = static_cast<std::size_t>(params.population);
  const auto n_elite = static_cast<std::size_t>(params.elite);
  const double radius = problem.vehicle.radius_m;

  Random rng(params.seed);
  CubicGaResult result;
  // Fitness (ref. [32]): the length of a collision-free path; a colliding one is penalised by depth.
  const auto evaluate = [&](Individual& ind) {
    double length = 0.0;
    double min_distance = std::numeric_limits<double>::infinity();
    for (const BezierCurve& q : cubic_path(problem, ind.genes, params.pieces)) {
      length += q.arc_length();
      min_distance = std::min(min_distance, q.min_distance_to(single_risk(problem).position).value);
    }
    // A path touching the circle collides too: its depth gets a minimal positive share.
    const double depth = min_distance > radius ? 0.0 : (radius - min_distance) / radius + 1e-12;
    ind.cost = length * (1.0 + params.collision_penalty * depth);
    if (!std::isfinite(ind.cost)) ind.cost = std::numeric_limits<double>::max();
    ++result.evaluations;
  };
  const auto by_cost = [](const Individual& a, const Individual& b) { return a.cost < b.cost; };

  std::vector<Individual> pop(n, Individual{std::vector<double>(dim), 0.0});
  for (Individual& ind : pop)
    for (std::size_t i = 0; i < dim; ++i) ind.genes[i] = rng.uniform(bounds.lower[i], bounds.upper[i]);
  for (Individual& ind : pop) evaluate(ind);
  std::stable_sort(pop.begin(), pop.end(), by_cost);

  std::vector<double> weight(n);
  for (int gen = 1; gen <= params.generations; ++gen) {
    // Roulette with replacement, weight 1 / cost.
    double total = 0.0;
    for (std::size_t k = 0; k < n; ++k) total += weight[k] = 1.0 / pop[k].cost;
    const auto draw = [&]() -> const Individual& {
      double r = rng.uniform() * total;
      for (std::size_t k = 0; k < n; ++k) {
        r -= weight[k];
        if (r < 0.0) return pop[k];
      }
      return pop[n - 1];
    };
    std::vector<Individual> next(pop.begin(), pop.begin() + static_cast<std::ptrdiff_t>(n_elite));
    std::vector<Individual> children;
    children.reserve(n - n_elite + 1);
    while (children.size() < n - n_elite) {
      Individual a = draw();
      Individual b = draw();
      if (rng.uniform() < params.crossover_rate) {
        const std::size_t cut = 1 + rng.index(dim - 1);  // genes [cut, dim) swap
        for (std::size_t i = cut; i < dim; ++i) std::swap(a.genes[i], b.genes[i]);
      }
      children.push_back(std::move(a));
      if (children.size() < n - n_elite) children.push_back(std::move(b));
    }
    for (Individual& c : children) {
      for (std::size_t i = 0; i < dim; ++i) {
        if (rng.uniform() >= params.mutation_rate) continue;
        const double range = bounds.upper[i] - bounds.lower[i];
        c.genes[i] = std::clamp(c.genes[i] + params.mutation_scale * range * rng.normal(), bounds.lower[i], bounds.upper[i]);
      }
      evaluate(c);
      next.push_back(std::move(c));
    }
    pop = std::move(next);
    std::stable_sort(pop.begin(), pop.end(), by_cost);
  }
  result.genes = pop.front().genes;
  result.pieces = cubic_path(problem, result.genes, params.pieces);
  result.metrics = cubic_metrics(problem, result.pieces);
  return result;
}

}  // namespace riskpath
