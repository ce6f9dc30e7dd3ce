#include "riskpath/plan/budget.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "riskpath/error.hpp"

namespace riskpath {
namespace {

constexpr unsigned baseline_dimension = 5;  // the genes every pagmo baseline searches: x1, x2, x3, x4, h
constexpr unsigned sa_bin_size = 20;        // simulated_annealing: moves per range adjustment and gene (baselines.cpp)

const BaselineBudget& budget_of(const std::string& name) {
  for (const BaselineBudget& b : baseline_budgets())
    if (name == b.name) return b;
  std::string known;
  for (const BaselineBudget& b : baseline_budgets()) known += (known.empty() ? "" : ", ") + std::string(b.name);
  throw Error(fmt::format("algorithm \"{}\": not a pagmo baseline (known: {})", echo(name), known));
}

OptimizerSettings iga_for_budget(OptimizerSettings s, std::int64_t budget) {
  const IgaParams& iga = s.iga;
  const auto children = static_cast<std::int64_t>(iga_sizes(iga).children);
  if (children < 1) {
    throw Error(fmt::format("iga: optimizer.elite_fraction = {} and optimizer.roulette_fraction = {} leave no "
                            "children of a population of {}, so no budget covers a generation",
                            iga.elite_fraction, iga.roulette_fraction, iga.population));
  }
  const std::int64_t generations = (budget - iga.population) / children;
  if (generations < 1) {
    throw Error(fmt::format("evaluation budget {} too small for iga: needs at least {} (population {} + {} "
                            "children of one generation)",
                            budget, iga.population + children, iga.population, children));
  }
  s.iga.generations = static_cast<int>(std::min<std::int64_t>(generations, 1000000));
  s.iga.stop_after_stall = 0;
  return s;
}

OptimizerSettings fast_for_budget(OptimizerSettings s, std::int64_t budget) {
  // The searches keep their evaluations; the samples get the rest. No escalation, and no search
  // beside the last round's: the budget is the budget.
  const std::int64_t searches = static_cast<std::int64_t>(fast_evaluation_count(s.fast)) - s.fast.samples;
  const std::int64_t samples = budget - searches;
  if (samples < 8) {
    throw Error(fmt::format("evaluation budget {} too small for fast: needs at least {} (8 samples + {} for the "
                            "local searches)", budget, searches + 8, searches));
  }
  s.fast.samples = static_cast<int>(std::min<std::int64_t>(samples, 100000));
  s.fast.escalation_evaluations = 0;
  s.fast.last_round_both_sides = false;
  return s;
}

}  // namespace

double fast_evaluation_count(const FastParams& params) {
  double total = params.samples + params.local.polish_evaluations;
  double per_start = params.local.first_evaluations;
  for (int pool = params.starts; pool >= 1; pool = pool == 1 ? 0 : (pool + 1) / 2) {
    total += pool * per_start;
    per_start = std::ceil(per_start * params.local.growth);
  }
  return total;
}

std::int64_t default_budget(const OptimizerSettings& settings) {
  switch (settings.algorithm) {
    case Algorithm::iga: return static_cast<std::int64_t>(iga_evaluation_count(settings.iga));
    case Algorithm::fast: return static_cast<std::int64_t>(fast_evaluation_count(settings.fast));
  }
  throw Error("default_budget: unknown algorithm");
}

OptimizerSettings settings_for_budget(const OptimizerSettings& base, std::int64_t budget) {
  switch (base.algorithm) {
    case Algorithm::iga: return iga_for_budget(base, budget);
    case Algorithm::fast: return fast_for_budget(base, budget);
  }
  throw Error("settings_for_budget: unknown algorithm");
}

CubicGaParams cubic_settings_for_budget(std::int64_t budget, std::uint64_t seed) {
  CubicGaParams p;
  p.seed = seed;
  const std::int64_t children = p.population - p.elite;
  const std::int64_t generations = (budget - p.population) / children;
  if (generations < 1) {
    throw Error(fmt::format("evaluation budget {} too small for {}: needs at least {} (population {} + {} children "
                            "of one generation)",
                            budget, cubic_baseline_name, p.population + children, p.population, children));
  }
  p.generations = static_cast<int>(std::min<std::int64_t>(generations, 1000000));
  return p;
}

const std::vector<BaselineBudget>& baseline_budgets() {
  static const std::vector<BaselineBudget> table = {
      {"pso", 50, 50, "generations"},
      {"simulated_annealing", 1, sa_bin_size * baseline_dimension, "temperature steps"},
      {"gaco", 100, 100, "generations"},
      {"sga", 100, 100, "generations"},
      {"de", 50, 50, "generations"},
      {"sade", 50, 50, "generations"},
      {"cmaes", 20, 20, "generations"},
      {"xnes", 20, 20, "generations"},
      {"ihs", 100, 1, "generations"},
      {"cstrs_self_adaptive", 50, 50, "iterations of de(1 generation)"},
  };
  return table;
}

std::vector<std::string> baseline_names() {
  std::vector<std::string> names;
  for (const BaselineBudget& b : baseline_budgets()) names.emplace_back(b.name);
  return names;
}

std::int64_t baseline_generations(const std::string& algorithm, std::int64_t evaluation_budget) {
  const BaselineBudget& b = budget_of(algorithm);
  const std::int64_t minimum = b.population + b.evaluations_per_generation;
  if (evaluation_budget < minimum) {
    throw Error(fmt::format("evaluation budget {} too small for {}: needs at least {} (population {} + one of its {})",
                            evaluation_budget, b.name, minimum, b.population, b.generation_word));
  }
  const std::int64_t generations = (evaluation_budget - b.population) / b.evaluations_per_generation;
  if (generations > 4000000000LL) throw_field_error("evaluation budget", static_cast<double>(evaluation_budget), "too large");
  return generations;
}

}  // namespace riskpath
