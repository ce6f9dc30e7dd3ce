#pragma once
// What every optimiser sees: a score function over a box of genes, and what it returns.

#include <array>
#include <bitset>
#include <cstdint>
#include <functional>
#include <vector>

namespace riskpath {

/// Signed constraint margins of a candidate, each <= 0 where its limit holds: room for 36; a score
/// function fills those it has and leaves the rest at 0.
using Margins = std::array<double, 36>;
/// Which of a score's margins a local optimiser follows as constraints (bit i: margins[i]).
using MarginSet = std::bitset<std::tuple_size_v<Margins>>;

/// A candidate's objective and graded constraint violation (0 iff feasible).
struct Score {
  double objective = 0.0;  ///< to minimise; meaningful for feasible candidates
  double violation = 0.0;  ///< >= 0; 0 iff feasible
  /// Signed distance to the nearest limit, for local optimisers that follow constraints
  /// (e.g. COBYLA): the violation where infeasible, <= 0 (how close the nearest limit is, as a
  /// share of it) where feasible.
  double margin = 0.0;
  /// Per-limit signed margins, each <= 0 inside its limit, for optimisers that follow several
  /// constraints (0 where a score function gives none; the avoidance path's layout:
  /// model/fitness.hpp).
  Margins margins{};
  bool feasible() const { return violation == 0.0; }
};

/// Feasibility-first order (Deb's rule): feasible before infeasible; feasible by objective,
/// infeasible by violation.
bool better(const Score& a, const Score& b);

/// Box bounds on the genes; lower[i] <= upper[i].
struct Bounds {
  std::vector<double> lower;
  std::vector<double> upper;
  std::size_t dimension() const { return lower.size(); }
};

using ScoreFunction = std::function<Score(const std::vector<double>&)>;

/// One generation's best, for convergence plots (paper Figures 14, 17, 23).
struct GenerationRecord {
  double best_objective = 0.0;  ///< best-ever objective (meaningful if feasible)
  double best_violation = 0.0;  ///< best-ever violation (0 once a feasible candidate exists)
  int feasible_count = 0;       ///< feasible individuals in this generation
};

struct OptimizerResult {
  std::vector<double> best;   ///< best genes found
  Score best_score;
  int generations = 0;        ///< generations run
  std::int64_t evaluations = 0;  ///< score-function calls
  std::vector<GenerationRecord> history;  ///< one entry per generation, the initial one first
  /// Stopped on its own criterion (generations run out, stall, tolerance), not on a deadline.
  bool converged = true;
};

}  // namespace riskpath
