#include "riskpath/plan/chain_planner.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <functional>
#include <span>

#include <fmt/format.h>

#include "detail/parallel.hpp"
#include "detail/random.hpp"
#include "optimize/detail/multistart.hpp"
#include "plan/detail/archive.hpp"
#include "plan/detail/tighten.hpp"
#include "riskpath/error.hpp"
#include "riskpath/model/infeasibility.hpp"

namespace riskpath {
namespace {

using Clock = std::chrono::steady_clock;

/// The chain's genes on the unit cube: u in [0, 1]^n for lower + u (upper - lower), so that one
/// COBYLA step is the same share of every gene's range (offsets, shares and the exit differ in
/// scale by orders of magnitude).
struct UnitBox {
  const Bounds& genes;
  std::vector<double> to_genes(const std::vector<double>& u) const {
    std::vector<double> g(u.size());
    for (std::size_t i = 0; i < u.size(); ++i) g[i] = genes.lower[i] + u[i] * (genes.upper[i] - genes.lower[i]);
    return g;
  }
  Bounds unit() const { return {std::vector<double>(genes.dimension(), 0.0), std::vector<double>(genes.dimension(), 1.0)}; }
};

/// The first stage's genes: each segment symmetric about its middle, as Q2 mirrors Q1 in the
/// paper's path, so that a segment has two shares instead of four. Laid out as the offsets, then
/// two shares per segment, then the exit, on the unit cube; `full` gives the chain's unit cube
/// (shares sorted into Fit4's order: p1 = min, p2 = max, p3 = 1 - p2, p4 = 1 - p1).
struct Symmetric {
  std::size_t knots, full_dimension;
  std::size_t dimension() const { return knots + 2 * (knots + 1) + 1; }
  std::vector<double> full(const std::vector<double>& r) const {
    std::vector<double> u(full_dimension);
    std::copy(r.begin(), r.begin() + static_cast<std::ptrdiff_t>(knots), u.begin());
    for (std::size_t s = 0; s <= knots; ++s) {
      const double a = std::min(r[knots + 2 * s], r[knots + 2 * s + 1]), b = std::max(r[knots + 2 * s], r[knots + 2 * s + 1]);
      double* q = u.data() + knots + 4 * s;
      q[0] = a, q[1] = b, q[2] = 1.0 - b, q[3] = 1.0 - a;
    }
    u.back() = r.back();
    return u;
  }
};

/// The sides the inner knots pass on (the signs of their offsets, from the first `knots` unit
/// genes), as bits.
std::uint64_t sides(const std::vector<double>& u, const Bounds& genes, std::size_t knots) {
  std::uint64_t bits = 0;
  for (std::size_t i = 0; i < knots && i < 64; ++i)
    bits |= std::uint64_t{genes.lower[i] + u[i] * (genes.upper[i] - genes.lower[i]) > 0.0} << i;
  return bits;
}

/// `problem` with each limit the exact report `e` says is broken tightened by the excess (1e-6
/// more); each risk's keep-out radius by its own, from the report's distance (in the plane, where
/// the road bends).
PlanningProblem tightened(const PlanningProblem& problem, const PlanningProblem& original, const Evaluation& e) {
  PlanningProblem p = problem;
  detail::tighten_vehicle(p.vehicle, original.vehicle, e.metrics);
  for (const Violation& v : e.violations) {
    if (v.limit != "min_distance" || !(v.value > 0.0)) continue;
    RiskPoint& r = p.risks[v.risk < 0 ? 0 : static_cast<std::size_t>(v.risk)];
    r.radius_m = keep_out_m(r, p.vehicle) * std::max(1.0 + 1e-9, v.bound / v.value * (1.0 + 1e-6));
  }
  return p;
}

/// Escalation rounds of plan_chain where nothing feasible is found (each 4x the samples, 2x the starts).
constexpr int escalation_rounds = 2;

/// The free shapes' polish budget (its first run's and its restarts', and so the back-off's polish
/// against tightened limits), times the first stage's for as many genes (per_genes): in the
/// chain's 5 K + 5 genes a COBYLA run of that budget is still descending where the least risk lies
/// on a long ridge of active limits (chain suite, seeds 1..3: gap p90 1.83% -> 1.35%, p99 9.45%
/// -> 3.87%; field5-003 9.45% -> 3.87%).
constexpr int free_polish_factor = 3;

/// Starts for the multistart: the best sample of each pattern of sides first, then the best
/// others, `count` in all (Deb's rule; `samples` sorted here).
std::vector<std::vector<double>> starts_of(std::vector<std::pair<std::vector<double>, Score>>& samples,
                                           const Bounds& genes, std::size_t knots, std::size_t count) {
  std::stable_sort(samples.begin(), samples.end(), [](const auto& a, const auto& b) { return better(a.second, b.second); });
  std::vector<std::vector<double>> starts;
  std::vector<std::uint64_t> patterns;
  for (const auto& [u, s] : samples) {
    if (starts.size() == count) break;
    const std::uint64_t side = sides(u, genes, knots);
    if (std::find(patterns.begin(), patterns.end(), side) != patterns.end()) continue;
    patterns.push_back(side), starts.push_back(u);
  }
  for (const auto& [u, s] : samples) {
    if (starts.size() == count) break;
    if (std::find(starts.begin(), starts.end(), u) == starts.end()) starts.push_back(u);
  }
  return starts;
}

/// The genes of the best `count` of `scored` (Deb's rule, ties in their order), best first.
std::vector<std::vector<double>> best_genes(std::vector<std::pair<std::vector<double>, Score>> scored, std::size_t count) {
  std::stable_sort(scored.begin(), scored.end(), [](const auto& a, const auto& b) { return better(a.second, b.second); });
  std::vector<std::vector<double>> genes;
  for (std::size_t i = 0; i < scored.size() && i < count; ++i) genes.push_back(std::move(scored[i].first));
  return genes;
}

/// Each of `genes` with its score, in their order, scored side by side on at most `threads`
/// threads (detail::parallel_for; the scores do not depend on the threads).
std::vector<std::pair<std::vector<double>, Score>> score_each(std::vector<std::vector<double>> genes, const ScoreFunction& score,
                                                              unsigned threads) {
  std::vector<std::pair<std::vector<double>, Score>> out(genes.size());
  detail::parallel_for(genes.size(), threads, [&](std::size_t i) {
    const Score s = score(genes[i]);
    out[i] = {std::move(genes[i]), s};
  });
  return out;
}

/// A local search (detail::multistart) from each of `starts` alone, side by side on at most
/// `threads` threads, in their order; one that finds the plan `out_of_time` as it begins is not
/// run (its result empty).
std::vector<OptimizerResult> search_each(const std::vector<std::vector<double>>& starts, const ScoreFunction& score,
                                         const Bounds& bounds, const std::function<MultistartParams()>& params,
                                         const std::function<bool()>& out_of_time, unsigned threads) {
  std::vector<OptimizerResult> results(starts.size());
  detail::parallel_for(starts.size(), threads, [&](std::size_t i) {
    if (!out_of_time()) results[i] = detail::multistart(score, bounds, {starts[i]}, params());
  });
  return results;
}

/// Inner knot k's offset `h_m` as a unit gene (clamped to its bounds); `if_fixed` where its bounds
/// leave it no width (a corridor of none), where every unit gene gives the same offset.
double unit_offset(const Bounds& genes, std::size_t k, double h_m, double if_fixed) {
  const double width = genes.upper[k] - genes.lower[k];
  return width > 0.0 ? std::clamp((h_m - genes.lower[k]) / width, 0.0, 1.0) : if_fixed;
}

/// How an inner knot passes the risks nearest it (at their offset d from the road where it
/// bends): just left of them all or just right of them all (offsets, m, `pass_margin_m` outside
/// their keep-out circles; -inf and +inf where none is nearest), and whether the global path
/// clears them.
struct KnotPass {
  double left_m = -INFINITY, right_m = INFINITY;
  bool road_clear = true;
};
constexpr double pass_margin_m = 0.3;

std::vector<KnotPass> knot_passes(const ChainFitness& fitness) {
  const PlanningProblem& problem = fitness.problem();
  const std::vector<double>& knot_x = fitness.knot_x_m();
  std::vector<KnotPass> passes(knot_x.size());
  for (const RiskPoint& r : problem.risks) {
    const Vec2 at = problem.road ? problem.road->project(r.position) : r.position;
    const auto nearest = std::min_element(knot_x.begin(), knot_x.end(), [&](double a, double b) {
      return std::abs(a - at.x) < std::abs(b - at.x);
    });
    KnotPass& pass = passes[static_cast<std::size_t>(nearest - knot_x.begin())];
    const double radius = keep_out_m(r, problem.vehicle) + pass_margin_m;
    pass.left_m = std::max(pass.left_m, at.y + radius), pass.right_m = std::min(pass.right_m, at.y - radius);
    pass.road_clear = pass.road_clear && std::abs(at.y) > radius;
  }
  return passes;
}

/// Structured starts of the first stage: each inner knot passes its risks (at their offset d
/// from the road where it bends) on the left, on the right (just outside their keep-out circles),
/// or stays on the global path where that clears them (`passes`, knot_passes); the segments take
/// the paper's shape (shares 0.1 and 0.45) and the exit the span of the last segment. A beam
/// search over the knots in order (the knots not yet chosen stay at their first choice), then
/// over the exit (the last span or the shortest), keeps the `width` best patterns; returns the
/// best `count` of them (unit genes of the symmetric stage, best first). Stops at the step where
/// `out_of_time`.
std::vector<std::vector<double>> patterned_starts(const ChainFitness& fitness, const std::vector<KnotPass>& passes,
                                                  const ScoreFunction& symmetric_score, std::size_t dimension,
                                                  std::size_t width, std::size_t count,
                                                  const std::function<bool()>& out_of_time, unsigned threads) {
  constexpr double first_share = 0.1, second_share = 0.45;
  const Bounds& genes = fitness.bounds();
  const std::vector<double>& knot_x = fitness.knot_x_m();
  const std::size_t knots = knot_x.size();
  // Each knot's choices of offset, as unit genes.
  std::vector<std::vector<double>> choices(knots);
  for (std::size_t k = 0; k < knots; ++k) {
    const auto unit = [&](double h) { return unit_offset(genes, k, h, 0.0); };
    if (passes[k].road_clear) choices[k].push_back(unit(0.0));
    choices[k].push_back(unit(passes[k].left_m));
    choices[k].push_back(unit(passes[k].right_m));
  }
  std::vector<double> base(dimension);
  for (std::size_t k = 0; k < knots; ++k) base[k] = choices[k][0];
  for (std::size_t s = 0; s <= knots; ++s) base[knots + 2 * s] = first_share, base[knots + 2 * s + 1] = second_share;
  const double last_span = knots > 1 ? knot_x[knots - 1] - knot_x[knots - 2] : knot_x[0];
  base.back() = std::clamp((last_span - genes.lower.back()) / (genes.upper.back() - genes.lower.back()), 0.0, 1.0);
  std::vector<std::pair<std::vector<double>, Score>> beam = {{base, symmetric_score(base)}};
  const auto by_score = [](const auto& a, const auto& b) { return better(a.second, b.second); };
  // One step of the beam: every pattern as it is and with gene `g` at each other of `values`, the
  // `width` best kept.
  const auto widen = [&](std::size_t g, std::span<const double> values) {
    std::vector<std::vector<double>> variants;
    std::vector<std::size_t> variants_of(beam.size(), 0);
    for (std::size_t b = 0; b < beam.size(); ++b) {
      for (const double value : values) {
        if (value == beam[b].first[g]) continue;  // (the pattern as it is, once)
        variants.push_back(beam[b].first);
        variants.back()[g] = value;
        ++variants_of[b];
      }
    }
    std::vector<std::pair<std::vector<double>, Score>> scored = score_each(std::move(variants), symmetric_score, threads);
    std::vector<std::pair<std::vector<double>, Score>> next;
    for (std::size_t b = 0, i = 0; b < beam.size(); ++b) {  // each pattern, then its variants
      next.push_back(std::move(beam[b]));
      for (std::size_t j = 0; j < variants_of[b]; ++j) next.push_back(std::move(scored[i++]));
    }
    std::stable_sort(next.begin(), next.end(), by_score);
    if (next.size() > width) next.resize(width);
    beam = std::move(next);
  };
  for (std::size_t k = 0; k < knots && !out_of_time(); ++k) widen(k, std::span<const double>(choices[k]).subspan(1));
  // The exit too: the last segment's span, or the shortest (where the last knot is on the global
  // path, the path may end there).
  if (!out_of_time()) widen(dimension - 1, std::array{0.0});
  return best_genes(std::move(beam), count);
}

constexpr std::size_t sample_batch = 64;  // random samples drawn, then scored side by side, between checks of the time
constexpr int detour_levels = 64;  // offsets of the detours on each side, evenly out to the widest bound

/// How far a detour's segment may rise over a run L. The detours start from the paper's segment
/// shape (shares 0.1 and 0.45): its steepest slope, at its middle, is 5/3 rise / L, and its largest
/// curvature, for a small rise, 4.78 rise / L^2; with a fifth to spare. With `k_max` infinite, the
/// heading limit only: 0.5 L tan(heading).
struct DetourReach {
  double tan_heading;  ///< tan of the heading limit, > 0
  double k_max;        ///< the curvature limit, 1/m; infinite for the heading limit only
  static constexpr double slope = 5.0 / 3.0, curvature = 4.78, spare = 1.2;
  /// The largest rise, m, over a run of `run_m`.
  double rise_m(double run_m) const {
    const double by_heading = run_m * tan_heading / slope;
    return (std::isinf(k_max) ? by_heading : std::min(by_heading, k_max * run_m * run_m / curvature)) / spare;
  }
  /// The shortest run, m, that rises `rise_m` (rise_m's inverse).
  double run_m(double rise_m) const {
    const double by_heading = spare * slope * rise_m / tan_heading;
    return std::isinf(k_max) ? by_heading : std::max(by_heading, std::sqrt(spare * curvature * rise_m / k_max));
  }
};

/// The two kinds of detour line: `even`, every knot of the detour at the line's offset as far as
/// the heading limit lets it reach; `around`, as far as both the heading and the curvature limits
/// let each segment rise, and past its knot's risks where the line's offset lies among them
/// (detour_offset).
enum class Detours { even, around };

/// A detour's offset, m, for a knot that `pass` tells how to pass: `h_m` to `side` (+1 left, -1
/// right), within the offsets [`lower_m`, `upper_m`] it can reach; where that lies among the
/// knot's risks, just past them on that side, or on the other where that side is out of reach
/// (however far: the bounds clamp it later).
double detour_offset(const KnotPass& pass, double side, double h_m, double lower_m, double upper_m) {
  const double h = std::clamp(side * h_m, lower_m, upper_m);
  if (!(h > pass.right_m && h < pass.left_m)) return h;
  const double near = side > 0 ? pass.left_m : pass.right_m, far = side > 0 ? pass.right_m : pass.left_m;
  return near >= lower_m && near <= upper_m ? near : far;
}

/// Detours of the first stage (unit genes of the symmetric stage, scored): the inner knots from
/// knot `from` on at one offset h from the global path (the detour leaves `base` there), on
/// either side, at `detour_levels` even steps out to the widest bound, each knot at most as far
/// from the knot before the detour (the road, for the first) as the segments between can rise
/// (DetourReach; not from a start state's offset: these are starts only), as `kind` says (past
/// the risks as `passes` tells, knot_passes), then clamped to the bounds, and the exit long
/// enough to come back from the last; the knots before it and the segments as `base`. Appends to
/// `minima` the local minima of each side's line (no worse than a neighbour; the ends have one)
/// not in it yet. A field that decays slowly is least costly passed wide of its risks, all of
/// them or, where the first leave a gap between them, the later ones: basins the structured
/// starts do not reach.
void detour_minima(const std::vector<double>& base, const ChainFitness& fitness, const std::vector<KnotPass>& passes,
                   const ScoreFunction& symmetric_score, Detours kind, std::size_t from, unsigned threads,
                   std::vector<std::pair<std::vector<double>, Score>>& minima) {
  const Bounds& genes = fitness.bounds();
  const std::vector<double>& knot_x = fitness.knot_x_m();
  const std::size_t knots = knot_x.size();
  const double tan_heading = std::tan(fitness.problem().vehicle.max_heading_rad);
  const DetourReach can{tan_heading, kind == Detours::even ? INFINITY : fitness.max_curvature()};
  const auto offset_m = [&](const std::vector<double>& v, std::size_t k) { return genes.lower[k] + v[k] * (genes.upper[k] - genes.lower[k]); };
  const double exit_lower = genes.lower.back(), exit_width = genes.upper.back() - exit_lower;
  const double base_exit_m = exit_lower + base.back() * exit_width;
  double reach_m = 0.0;
  for (std::size_t k = 0; k < knots; ++k) reach_m = std::max({reach_m, genes.upper[k], -genes.lower[k]});
  const double before_m = from > 0 ? offset_m(base, from - 1) : 0.0, before_x = from > 0 ? knot_x[from - 1] : 0.0;
  for (const double side : {-1.0, 1.0}) {
    std::vector<std::vector<double>> levels;
    for (int level = 1; level <= detour_levels; ++level) {
      std::vector<double> v = base;
      const double h_m = reach_m * level / detour_levels;
      double knot_reach_m = 0.0;  // how far from the knot before the detour this knot can be
      for (std::size_t k = from; k < knots; ++k) {
        knot_reach_m += can.rise_m(knot_x[k] - (k > from ? knot_x[k - 1] : before_x));
        const double lower_m = before_m - knot_reach_m, upper_m = before_m + knot_reach_m;
        const double h = kind == Detours::even ? std::clamp(side * h_m, lower_m, upper_m)
                                               : detour_offset(passes[k], side, h_m, lower_m, upper_m);
        v[k] = unit_offset(genes, k, h, v[k]);
      }
      v.back() = std::clamp((std::max(base_exit_m, can.run_m(std::abs(offset_m(v, knots - 1)))) - exit_lower) / exit_width, 0.0, 1.0);
      levels.push_back(std::move(v));
    }
    const std::vector<std::pair<std::vector<double>, Score>> line = score_each(std::move(levels), symmetric_score, threads);
    for (std::size_t i = 0; i < line.size(); ++i) {
      const bool low = (i == 0 || !better(line[i - 1].second, line[i].second)) &&
                       (i + 1 == line.size() || !better(line[i + 1].second, line[i].second));
      const bool seen = std::any_of(minima.begin(), minima.end(), [&](const auto& b) { return b.first == line[i].first; });
      if (low && !seen) minima.push_back(line[i]);
    }
  }
}

/// The first stage's answer (unit genes of the symmetric stage) with its inner knots moved to the
/// other side of the global path: all of them (its mirror image), then each alone where there are
/// several. Two risks on opposite sides make basins of much the same depth, which the halving
/// tells apart before either has converged (the chain suite's pair-opposite scenarios).
std::vector<std::vector<double>> side_moves(const std::vector<double>& best, const Bounds& genes, std::size_t knots) {
  const auto flipped = [&](std::size_t k) {
    return unit_offset(genes, k, -(genes.lower[k] + best[k] * (genes.upper[k] - genes.lower[k])), best[k]);
  };
  std::vector<std::vector<double>> moves{best};
  for (std::size_t k = 0; k < knots; ++k) moves.front()[k] = flipped(k);
  for (std::size_t k = 0; k < knots && knots > 1; ++k) {
    moves.push_back(best);
    moves.back()[k] = flipped(k);
  }
  // A knot on the global path (or in a corridor of no width) moves onto itself: no search there.
  std::erase(moves, best);
  return moves;
}

/// The multistart's last round's evaluations per start over its first round's, for `starts`
/// starts halved each round: growth^(rounds - 1).
double last_round_factor(const MultistartParams& p, std::size_t starts) {
  int rounds = 1;
  for (std::size_t n = starts; n > 1; n = (n + 1) / 2) ++rounds;
  return std::pow(p.growth, rounds - 1);
}

/// The fast planner's rounds and polish for n genes, their budgets per_genes; COBYLA follows the
/// chain's margins, and the start's corridor margin where `start_corridor`.
MultistartParams chain_search(const OptimizerSettings& settings, std::size_t n, bool start_corridor) {
  const FastParams& fast = settings.fast;
  MultistartParams local = fast.local;
  local.first_evaluations = detail::per_genes(local.first_evaluations, n);
  local.polish_evaluations = detail::per_genes(local.polish_evaluations, n);
  local.polish_extension_evaluations = detail::per_genes(local.polish_extension_evaluations, n);
  local.pattern_move_evaluations = detail::per_genes(local.pattern_move_evaluations, n);
  local.first_step = fast.local_step_share;
  local.polish_step = fast.polish_step_share;
  local.threads = settings.threads;
  local.margins.reset();
  for (std::size_t i = 0; i < chain_margins; ++i) local.margins.set(i);
  local.margins.set(start_corridor_margin, start_corridor);
  local.round_margins = local.margins;
  return local;
}

}  // namespace

void require_planner_for(const PlanningProblem& problem, const OptimizerSettings& settings) {
  if (needs_chain(problem) && settings.algorithm != Algorithm::fast)
    throw Error(fmt::format("optimizer.algorithm = {}: the paper's GA plans past one risk on a straight road, with the "
                            "vehicle's keep-out radius; this scenario is planned by fast", to_string(settings.algorithm)));
}

bool chain_plans_instead(const PlanningProblem& problem, const OptimizerSettings& settings) {
  return !problem.start_state.on_global_path() && settings.algorithm == Algorithm::fast && !start_state_argument(problem);
}

OptimizerSettings settings_before_chain(const PlanningProblem& problem, const OptimizerSettings& settings) {
  OptimizerSettings before = settings;
  if (chain_plans_instead(problem, settings)) before.fast.escalate = false;
  return before;
}

ChainPlanResult plan_chain(const PlanningProblem& problem, const OptimizerSettings& settings) {
  validate(settings);
  const ChainFitness fitness(problem);
  const bool start_corridor = fitness.holds_start_in_corridor();
  const auto start = Clock::now();
  // Anytime planning (settings.time_budget_ms): each stage gets what is left, and ends with the best so far.
  const auto elapsed_ms = [&] { return std::chrono::duration<double, std::milli>(Clock::now() - start).count(); };
  const std::function<bool()> out_of_time = [&] { return settings.time_budget_ms > 0.0 && elapsed_ms() >= settings.time_budget_ms; };
  const auto with_time_left = [&](MultistartParams p) {
    if (settings.time_budget_ms > 0.0) p.max_time_ms = std::max(1e-3, settings.time_budget_ms - elapsed_ms());
    return p;
  };
  const UnitBox box{fitness.bounds()};
  const Bounds unit = box.unit();
  const std::size_t knots = fitness.knot_x_m().size(), n = unit.dimension();
  std::atomic<std::int64_t> used{0};  // (the local searches may run side by side)
  detail::Archive archive;  // of the original problem's score only
  const auto unit_score = [&](const ChainFitness& f) {
    return ScoreFunction([&f, &box, &used, &archive, &fitness](const std::vector<double>& u) {
      ++used;
      const Score s = f.score(box.to_genes(u));
      if (&f == &fitness) archive.offer(u, s);
      return s;
    });
  };
  const ScoreFunction score = unit_score(fitness);

  // First stage: symmetric segments, random samples, the multistart. Then the free shapes: a
  // polish from its best.
  const Symmetric symmetric{knots, n};
  const std::size_t m = symmetric.dimension();
  const ScoreFunction symmetric_score = [&](const std::vector<double>& r) { return score(symmetric.full(r)); };
  detail::Random random(settings.iga.seed);
  std::vector<std::pair<std::vector<double>, Score>> samples;
  const Bounds symmetric_cube{std::vector<double>(m, 0.0), std::vector<double>(m, 1.0)};
  const std::size_t start_count = static_cast<std::size_t>(settings.fast.starts);
  const std::vector<KnotPass> passes = knot_passes(fitness);
  const std::vector<std::vector<double>> patterned = patterned_starts(fitness, passes, symmetric_score, m, 2 * start_count,
                                                                      (start_count + 1) / 2, out_of_time, settings.threads);
  // Where nothing feasible is found, escalation as the fast planner's (run_fast): rounds of 4x the
  // samples and 2x the starts, each with twice the evaluations, before the planner says no.
  OptimizerResult first;
  std::size_t sample_count = static_cast<std::size_t>(settings.fast.samples) * (knots + 1), starts_now = start_count;
  MultistartParams search = chain_search(settings, m, start_corridor);
  for (int round = 0; round <= escalation_rounds; ++round) {
    while (samples.size() < sample_count && !(samples.size() > 0 && out_of_time())) {
      std::vector<std::vector<double>> batch(std::min(sample_batch, sample_count - samples.size()), std::vector<double>(m));
      for (std::vector<double>& r : batch)
        for (double& v : r) v = random.uniform();
      for (auto& entry : score_each(std::move(batch), symmetric_score, settings.threads)) samples.push_back(std::move(entry));
    }
    std::vector<std::vector<double>> starts = round == 0 ? patterned : std::vector<std::vector<double>>{};
    for (std::vector<double>& u : starts_of(samples, fitness.bounds(), knots, starts_now - starts.size()))
      starts.push_back(std::move(u));
    const OptimizerResult found = detail::multistart(symmetric_score, symmetric_cube, starts, with_time_left(search));
    if (first.best.empty() || better(found.best_score, first.best_score)) first = found;
    if (first.best_score.feasible() || out_of_time()) break;
    if (round == 0) search.first_evaluations *= 2;
    sample_count *= 4, starts_now *= 2;
  }
  // Detours: a multistart each for the lines from the road of each kind, and one for the lines
  // of both kinds that leave the best structured start at a later knot, as the first round's (the
  // halving would judge them against the structured starts, or against each other, before either
  // had converged). The best answer stands in for the first stage's where that found nothing
  // feasible; otherwise each is polished beside it, below (which of them polishes to the least is
  // told only then).
  std::vector<OptimizerResult> detours;
  std::vector<std::vector<std::pair<Detours, std::size_t>>> lines = {{{Detours::even, 0}}, {{Detours::around, 0}}};
  if (knots > 1) lines.emplace_back();
  for (const Detours kind : {Detours::even, Detours::around})
    for (std::size_t from = 1; from < knots; ++from) lines.back().emplace_back(kind, from);
  for (const auto& searched : lines) {
    if (patterned.empty() || out_of_time()) break;
    std::vector<std::pair<std::vector<double>, Score>> minima;
    for (const auto& [kind, from] : searched)
      detour_minima(patterned.front(), fitness, passes, symmetric_score, kind, from, settings.threads, minima);
    const std::vector<std::vector<double>> wide = best_genes(std::move(minima), (start_count + 1) / 2);
    detours.push_back(detail::multistart(symmetric_score, symmetric_cube, wide, with_time_left(chain_search(settings, m, start_corridor))));
  }
  const auto best_detour = std::min_element(detours.begin(), detours.end(), [](const auto& a, const auto& b) { return better(a.best_score, b.best_score); });
  if (best_detour != detours.end() && !first.best_score.feasible() && better(best_detour->best_score, first.best_score)) {
    first.best = best_detour->best, first.best_score = best_detour->best_score;
    first.history.push_back({first.best_score.objective, first.best_score.violation, int{first.best_score.feasible()}});
    ++first.generations;
    detours.erase(best_detour);  // now the first stage's answer
  }
  // Side moves: from each, a local search with the halving's last round's evaluations (and the
  // polish), the best kept; the next best, where feasible, is polished beside it (two sides of
  // much the same depth in the symmetric stage may not be so once the shapes are free).
  std::vector<std::vector<double>> answers;  // the stages' answers, for the exact report's fallback
  std::vector<double> runner_up;  // the best other feasible end of the first stage and its side moves
  if (first.best_score.feasible()) answers.push_back(symmetric.full(first.best));
  if (first.best_score.feasible()) {
    MultistartParams move = search;
    move.first_evaluations = static_cast<int>(std::min(1e6, std::ceil(search.first_evaluations * last_round_factor(search, starts_now))));
    const std::vector<OptimizerResult> moved = search_each(side_moves(first.best, fitness.bounds(), knots), symmetric_score,
                                                           symmetric_cube, [&] { return with_time_left(move); }, out_of_time, settings.threads);
    int feasible = 0;
    std::vector<std::pair<std::vector<double>, Score>> ends{{first.best, first.best_score}};  // (ties: the earlier)
    for (const OptimizerResult& r : moved) {
      if (r.best.empty()) continue;  // (not run: out of time)
      feasible += r.best_score.feasible();
      ends.emplace_back(r.best, r.best_score);
    }
    std::stable_sort(ends.begin(), ends.end(), [](const auto& a, const auto& b) { return better(a.second, b.second); });
    first.best = ends.front().first, first.best_score = ends.front().second;
    const auto second = std::find_if(ends.begin() + 1, ends.end(), [&](const auto& e) { return e.second.feasible() && e.first != first.best; });
    if (second != ends.end()) runner_up = second->first;
    // One record for them all: the best ever, and how many of the moves ended feasible.
    first.history.push_back({first.best_score.objective, first.best_score.violation, feasible});
    ++first.generations;
    answers.push_back(symmetric.full(first.best));
  }
  MultistartParams polish = chain_search(settings, n, start_corridor);
  polish.polish_evaluations *= free_polish_factor;
  polish.first_evaluations = std::max(6, polish.polish_evaluations);
  polish.first_step = polish.polish_step;
  OptimizerResult run = first;
  run.best = symmetric.full(first.best);
  // The first stage's answer polished, and beside it the runner-up of the side moves and the
  // detours' answers, each as the first stage's; the best kept (a best-ever record each time one
  // betters it).
  std::vector<std::vector<double>> polish_from{run.best};
  if (!runner_up.empty()) {
    answers.push_back(symmetric.full(runner_up));
    polish_from.push_back(answers.back());
  }
  for (const OptimizerResult& detour : detours) {
    if (!detour.best_score.feasible() || !first.best_score.feasible()) continue;
    answers.push_back(symmetric.full(detour.best));
    polish_from.push_back(answers.back());
  }
  const std::vector<OptimizerResult> polished =
      search_each(polish_from, score, unit, [&] { return with_time_left(polish); }, out_of_time, settings.threads);
  if (const OptimizerResult& free = polished.front(); !free.best.empty()) {  // (empty: not run, out of time)
    if (better(free.best_score, run.best_score)) run.best = free.best, run.best_score = free.best_score;
    run.history.insert(run.history.end(), free.history.begin(), free.history.end());
    run.generations += free.generations;
    run.converged = free.converged;
  }
  for (std::size_t i = 1; i < polished.size(); ++i) {
    const OptimizerResult& free = polished[i];
    if (free.best.empty() || !better(free.best_score, run.best_score)) continue;
    run.best = free.best, run.best_score = free.best_score;
    run.history.push_back({run.best_score.objective, run.best_score.violation, 1});
    ++run.generations;
    run.converged = free.converged;
  }

  ChainPlanResult result;
  result.optimizer = run;
  result.params = fitness.to_params(box.to_genes(run.best));
  result.evaluation = fitness.evaluate(result.params);
  // Where the exact report rejects what the sampled score passed, polish again against limits
  // tightened by the excess, up to four times (each round from the last round's answer); a polish
  // that ends with nothing feasible under them searches towards feasibility, as the fast planner's
  // back-off does.
  PlanningProblem tight = problem;
  std::vector<double> from = run.best;
  Evaluation last = result.evaluation;
  for (int round = 0; round < 4 && !result.evaluation.feasible() && run.best_score.feasible() && !out_of_time(); ++round) {
    try {
      tight = tightened(tight, problem, last);
      const ChainFitness strict(tight);
      const ScoreFunction strict_score = unit_score(strict);
      OptimizerResult again = detail::multistart(strict_score, unit, {from}, with_time_left(polish));
      if (!again.best_score.feasible() && settings.fast.escalation_evaluations > 0 && !out_of_time())  // (none within a fixed budget)
        detail::restore_feasibility(strict_score, unit, with_time_left(polish), polish.margins, detail::per_genes(detail::restore_evaluations, n), again);
      if (!again.best_score.feasible()) break;
      from = again.best;
    } catch (const Error&) {
      break;  // the tightened problem is no longer valid: leave it there
    }
    const ChainParams p = fitness.to_params(box.to_genes(from));
    last = fitness.evaluate(p);
    if (last.feasible()) result.params = p, result.evaluation = last;
  }
  // Failing that, of the first stage's answers (before and after the side moves, and the runner-up),
  // the detours' and the archive (the later stages' best, and the archive, can all lie where the
  // score passed what the report rejects), the least risk the exact report accepts.
  if (!result.evaluation.feasible()) {
    for (const auto& [u, risk] : archive.entries()) answers.push_back(u);
    for (const std::vector<double>& u : answers) {
      const ChainParams p = fitness.to_params(box.to_genes(u));
      const Evaluation e = fitness.evaluate(p);
      if (e.feasible() && (!result.evaluation.feasible() || e.metrics.risk < result.evaluation.metrics.risk))
        result.params = p, result.evaluation = e;
    }
  }
  result.optimizer.evaluations = used.load();
  if (out_of_time()) result.optimizer.converged = false;
  result.runtime_ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
  result.status = result.evaluation.feasible() ? PlanStatus::planned : PlanStatus::infeasible;
  for (const Violation& v : result.evaluation.violations) result.reasons.push_back(v.describe());
  if (result.status == PlanStatus::infeasible)
    result.argument = start_state_argument(problem).value_or(corridor_blocked_argument(problem).value_or(""));
  return result;
}

}  // namespace riskpath
