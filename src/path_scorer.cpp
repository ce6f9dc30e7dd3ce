#include "detail/path_scorer.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <span>
#include <tuple>

#include "detail/bernstein.hpp"
#include "detail/gauss_legendre.hpp"
#include "detail/violation.hpp"

namespace riskpath::detail {
namespace {

// Every local maximum of the sampled |k| above a share of the limit is refined to the exact local
// maximum: 0.8 among the risk nodes, 0.5 on the coarser end ladders; so are a sampled heading and
// distance within these shares of their limits.
constexpr double curvature_refine_share = 0.8;
constexpr double ladder_refine_share = 0.5;
constexpr double heading_refine_share = 0.9;
constexpr double distance_refine_share = 1.05;

// Geometric ladders from the first Gauss-Legendre node towards each end: ratio 8, 9 steps, down
// to ~4e-11, so that a curvature spike of any width above that has a sampled local maximum next
// to it. They sample the curvature only.
constexpr int ladder_steps = 9;
constexpr double ladder_ratio = 0.125;
// Where the curve slows inside (an interior minimum of x' below this share of its largest value) it can turn
// sharply between nodes: there the exact, root-based search decides the curvature (when every
// other limit holds). Where its P2 -> P3 leg runs backwards (x3 < x2) the curvature is also
// sampled on a uniform grid of backtrack_samples intervals, and on one of local_samples intervals
// between the neighbours of each slowest risk node (spacing <= ~1/250 in u), before the local
// maxima are refined.
constexpr double speed_dip_share = 0.05;
constexpr int backtrack_samples = 64;
constexpr int local_samples = 48;

double binomial5(int i) { return i == 0 || i == 5 ? 1 : i == 1 || i == 4 ? 5 : 10; }
double binomial4(int i) { return i == 0 || i == 4 ? 1 : i == 2 ? 6 : 4; }
double binomial3(int i) { return i == 0 || i == 3 ? 1 : 3; }

/// Position and derivatives (by u) of Q1 at u.
struct Jet {
  double x, x1, x2, x3, x4, y, y1, y2, y3, y4;
};

/// A function's value and its derivative by u.
struct Slope {
  double f, df;
};

/// x(t) = sum c[i] t^i, the power basis of control values b0..b5.
struct Expansion {
  double c[6];
};

Expansion power_basis(double b0, double b1, double b2, double b3, double b4, double b5) {
  return {{b0, 5 * (b1 - b0), 10 * (b2 - 2 * b1 + b0), 10 * (b3 - 3 * b2 + 3 * b1 - b0),
           5 * (b4 - 4 * b3 + 6 * b2 - 4 * b1 + b0), b5 - 5 * b4 + 10 * b3 - 10 * b2 + 5 * b1 - b0}};
}

/// Q1 in Horner form, expanded about the nearer end of [0, 1] (t = u or t = 1 - u) so that
/// derivatives near a vanishing end leg keep their relative accuracy.
struct Quintic {
  Expansion front, back;
  double h;

  Quintic(const double (&b)[6], double h_)
      : front(power_basis(b[0], b[1], b[2], b[3], b[4], b[5])), back(power_basis(b[5], b[4], b[3], b[2], b[1], b[0])), h(h_) {}

  Jet at(double u) const {
    const bool from_back = u > 0.5;
    const double t = from_back ? 1.0 - u : u;
    const double* c = from_back ? back.c : front.c;
    const double x = ((((c[5] * t + c[4]) * t + c[3]) * t + c[2]) * t + c[1]) * t + c[0];
    const double x1 = (((5 * c[5] * t + 4 * c[4]) * t + 3 * c[3]) * t + 2 * c[2]) * t + c[1];
    const double x2 = ((20 * c[5] * t + 12 * c[4]) * t + 6 * c[3]) * t + 2 * c[2];
    const double x3 = (60 * c[5] * t + 24 * c[4]) * t + 6 * c[3];
    const double x4 = 120 * c[5] * t + 24 * c[4];
    // y = h s(u), s the quintic smoothstep 10u^3 - 15u^4 + 6u^5 (y0..y2 = 0, y3..y5 = h).
    const double s = t * t * t * (10 + t * (-15 + 6 * t));
    const double s1 = 30 * t * t * (1 - t) * (1 - t);
    const double s2 = 60 * t * (1 - t) * (1 - 2 * t);
    const double s3 = 60 * (1 + t * (-6 + 6 * t));
    const double s4 = 720 * t - 360;
    if (!from_back) return {x, x1, x2, x3, x4, h * s, h * s1, h * s2, h * s3, h * s4};
    return {x, -x1, x2, -x3, x4, h * (1 - s), h * s1, -h * s2, h * s3, -h * s4};  // d/du = -d/dt
  }
};

/// The root of f in [a, b] where fa = f(a).f and fb = f(b).f differ in sign: Newton steps from
/// the secant point, kept inside the shrinking bracket (bisection where a step leaves it).
template <class F>
double root_in(const F& f, double a, double fa, double b, double fb) {
  // The extremum's value is flat in u, so 1e-6 of the node spacing is ample.
  const double tolerance = 1e-6 * (b - a);
  double x = (a * fb - b * fa) / (fb - fa);
  if (!(x > a && x < b)) x = 0.5 * (a + b);
  for (int it = 0; it < 60 && b - a > tolerance; ++it) {
    const Slope s = f(x);
    if (s.f == 0.0) return x;
    if ((s.f > 0) == (fa > 0)) a = x, fa = s.f;
    else b = x;
    double next = x - s.f / s.df;
    if (!(next > a && next < b)) next = 0.5 * (a + b);
    if (std::abs(next - x) <= tolerance) return next;
    x = next;
  }
  return 0.5 * (a + b);
}

/// The extreme of value(u) near node i: the roots of `derivative` (a Slope: its value and its
/// own derivative) in [u[i-1], u[i]] and [u[i], u[i+1]], compared with the sample; `larger` says
/// which way is extreme.
template <class D, class V>
double refine(std::span<const double> u, std::size_t i, double sample, const D& derivative, const V& value,
              bool larger) {
  double best = sample;
  const double di = derivative(u[i]).f;
  for (std::size_t j : {i - 1, i + 1}) {
    if (j >= u.size()) continue;  // also i - 1 wrapped at i = 0
    const double dj = derivative(u[j]).f;
    if ((dj > 0) == (di > 0) || dj == 0.0 || di == 0.0) continue;
    const double r = j < i ? root_in(derivative, u[j], dj, u[i], di) : root_in(derivative, u[i], di, u[j], dj);
    const double v = value(r);
    if (larger ? v > best : v < best) best = v;
  }
  return best;
}

/// A u in [0, 1] where the quartic with Bernstein coefficients c is negative, or -1 where it is
/// not: subdivision until each piece's coefficients are all >= 0 (its convex hull) or a piece has
/// a negative end value; pieces still undecided 2^-40 wide count as nonnegative.
double negative_at(const double (&c)[5]) {
  struct Piece {
    double c[5], lo, hi;
    int depth;
  };
  Piece stack[48];
  int top = 0;
  stack[top++] = {{c[0], c[1], c[2], c[3], c[4]}, 0.0, 1.0, 0};
  while (top > 0) {
    const Piece p = stack[--top];
    if (p.c[0] < 0.0) return p.lo;
    if (p.c[4] < 0.0) return p.hi;
    if (std::all_of(p.c, p.c + 5, [](double v) { return v >= 0.0; }) || p.depth == 40) continue;
    Piece left{{}, p.lo, 0.5 * (p.lo + p.hi), p.depth + 1}, right{{}, left.hi, p.hi, p.depth + 1};
    bernstein_halves(p.c, 5, left.c, right.c);
    stack[top++] = right;
    stack[top++] = left;
  }
  return -1.0;
}

}  // namespace

void PathScorer::Table::add(double at, double w, bool on_ladder) {
  u.push_back(at);
  weight.push_back(w);
  ladder.push_back(on_ladder);
  const double v = 1.0 - at;
  for (int i = 0; i <= 5; ++i) b5[i].push_back(binomial5(i) * std::pow(v, 5 - i) * std::pow(at, i));
  for (int i = 0; i <= 4; ++i) b4[i].push_back(binomial4(i) * std::pow(v, 4 - i) * std::pow(at, i));
  for (int i = 0; i <= 3; ++i) b3[i].push_back(binomial3(i) * std::pow(v, 3 - i) * std::pow(at, i));
  s.push_back(at * at * at * (10 + at * (-15 + 6 * at)));
  s1.push_back(30 * at * at * v * v);
  s2.push_back(60 * at * v * (1 - 2 * at));
}

const PathScorer::Table& PathScorer::table() {
  // The same for every problem: built once (thread-safe static initialisation).
  static const Table nodes = [] {
    const GaussLegendreRule rule = gauss_legendre(risk_nodes);
    std::vector<std::tuple<double, double, bool>> at = {{0.0, 0.0, false}, {1.0, 0.0, false}};
    for (int i = 0; i < risk_nodes; ++i) at.emplace_back(rule.nodes[i], rule.weights[i], false);
    double t = rule.nodes.front();
    for (int k = 1; k <= ladder_steps; ++k) {
      t *= ladder_ratio;
      at.emplace_back(t, 0.0, true);
      at.emplace_back(1.0 - t, 0.0, true);
    }
    std::sort(at.begin(), at.end());
    Table table;
    for (const auto& [u, w, on_ladder] : at) table.add(u, w, on_ladder);
    return table;
  }();
  return nodes;
}

PathScorer::PathScorer(const ScorerSetup& setup) : s_(setup), nodes_(&table()) {
  const int exponent = unit_exponent(s_.x_mirror - s_.x_start);
  scale_ = std::ldexp(1.0, exponent);
  unit_max_curvature_ = std::ldexp(s_.max_curvature, exponent);
}

Score PathScorer::score(const AvoidanceParams& p) const {
  const double x0 = s_.x_start, x5 = s_.x_mirror;
  const double gaps[] = {p.x1 - x0, p.x2 - p.x1, p.x4 - p.x3, x5 - p.x4};
  const double ordering = ordering_violation(gaps, x5 - x0);
  if (ordering > 0.0) return {0.0, 1.0 + ordering, 1.0 + ordering, {0.0, 0.0, 0.0, 1.0 + ordering}};  // behind all ordered
  double violation = 0.0;
  if (p.h > s_.h_upper || p.h < s_.h_lower) {
    const double bound = p.h > 0 ? s_.h_upper : -s_.h_lower;
    violation += std::max(excess(std::abs(p.h), std::max(bound, 1e-9)), boundary_violation);
  }

  const double to_unit = 1.0 / scale_, scale = scale_;
  const double b[6] = {x0 * to_unit, p.x1 * to_unit, p.x2 * to_unit, p.x3 * to_unit, p.x4 * to_unit, x5 * to_unit};
  const double d1[5] = {5 * (b[1] - b[0]), 5 * (b[2] - b[1]), 5 * (b[3] - b[2]), 5 * (b[4] - b[3]), 5 * (b[5] - b[4])};
  const double d2[4] = {4 * (d1[1] - d1[0]), 4 * (d1[2] - d1[1]), 4 * (d1[3] - d1[2]), 4 * (d1[4] - d1[3])};
  const double h = p.h * to_unit, rx = s_.risk.x, ry = s_.risk.y, k_max = unit_max_curvature_;
  const Table& n = *nodes_;
  const std::size_t count = n.u.size();

  // Samples at the nodes (ascending u): |curvature| (at unit scale), heading ratio |y'| / x' (infinite where
  // x' <= 0: 90 deg or more), squared distance, and the risk integrand.
  double kappa[max_nodes];
  double full_x1[max_nodes], full_u[max_nodes];  // x' at the risk nodes and the ends, ascending u
  std::size_t full = 0;
  double max_ratio = 0.0, min_d2 = std::numeric_limits<double>::infinity(), integral = 0.0;
  std::size_t at_ratio = 0, at_d = 0;
  for (std::size_t k = 0; k < count; ++k) {
    const double x1 = d1[0] * n.b4[0][k] + d1[1] * n.b4[1][k] + d1[2] * n.b4[2][k] + d1[3] * n.b4[3][k] + d1[4] * n.b4[4][k];
    const double x2 = d2[0] * n.b3[0][k] + d2[1] * n.b3[1][k] + d2[2] * n.b3[2][k] + d2[3] * n.b3[3][k];
    const double y1 = h * n.s1[k], y2 = h * n.s2[k];
    const double cross = x1 * y2 - y1 * x2;
    const double speed2 = x1 * x1 + y1 * y1, speed = std::sqrt(speed2);
    // |N| / D^(3/2), not N^2 / D^3: squaring a small N would underflow (fuzz_evaluate, issue #7).
    kappa[k] = speed2 > 0.0 ? std::abs(cross) / (speed2 * speed) : (cross == 0.0 ? 0.0 : INFINITY);
    if (n.ladder[k]) continue;
    full_u[full] = n.u[k];
    full_x1[full++] = x1;
    const double ratio = x1 > 0.0 ? std::abs(y1) / x1 : (y1 == 0.0 && x1 == 0.0 ? 0.0 : INFINITY);
    if (!(ratio <= max_ratio)) max_ratio = ratio, at_ratio = k;
    const double x = b[0] * n.b5[0][k] + b[1] * n.b5[1][k] + b[2] * n.b5[2][k] + b[3] * n.b5[3][k] +
                     b[4] * n.b5[4][k] + b[5] * n.b5[5][k];
    const double dx = x * scale - rx, dy = p.h * n.s[k] - ry;
    const double dist2 = dx * dx + dy * dy;
    if (dist2 < min_d2) min_d2 = dist2, at_d = k;
    integral += n.weight[k] * std::exp(-s_.decay * std::sqrt(dist2)) * speed;
  }
  const Quintic quintic(b, h);
  const auto jet = [&quintic](double u) { return quintic.at(u); };

  // Fit2: heading, extreme at an inflection (N = 0).
  double heading = std::atan(max_ratio);
  if (heading <= s_.max_heading_rad && heading > heading_refine_share * s_.max_heading_rad) {
    const auto curl = [&jet](double u) {
      const Jet j = jet(u);
      return Slope{j.x1 * j.y2 - j.y1 * j.x2, j.x1 * j.y3 - j.y1 * j.x3};
    };
    const auto abs_heading = [&jet](double u) {
      const Jet j = jet(u);
      return std::atan2(std::abs(j.y1), j.x1);
    };
    heading = refine(n.u, at_ratio, heading, curl, abs_heading, true);
  }
  // Where P2 -> P3 runs backwards (x3 < x2), x' can dip below zero between the nodes: a heading of
  // 90 deg or more (180 on a straight line; fuzz_evaluate found such a dip that no node saw).
  if (p.x3 < p.x2 && heading <= s_.max_heading_rad) {
    const double backwards = negative_at(d1);
    if (backwards >= 0.0) {
      const Jet j = jet(backwards);
      heading = std::max(heading, std::atan2(std::abs(j.y1), std::min(j.x1, -0.0)));  // x' < 0 there
    }
  }
  violation += excess(heading, s_.max_heading_rad);

  // Fit3: clearance, closest where (B - r) . B' changes sign.
  double distance = std::sqrt(min_d2);
  if (distance > s_.radius_m && distance < distance_refine_share * s_.radius_m) {
    const auto approach = [&jet, scale, rx, ry](double u) {
      const Jet j = jet(u);
      const double dx = j.x * scale - rx, dy = j.y * scale - ry;
      return Slope{dx * j.x1 + dy * j.y1, scale * (j.x1 * j.x1 + j.y1 * j.y1) + dx * j.x2 + dy * j.y2};
    };
    const auto dist = [&jet, scale, rx, ry](double u) {
      const Jet j = jet(u);
      return std::hypot(j.x * scale - rx, j.y * scale - ry);
    };
    distance = refine(n.u, at_d, distance, approach, dist, false);
  }
  violation += clearance_violation(distance, s_.radius_m);

  // Fit1: curvature, from every sampled local maximum of |k| refined to the exact one, or from the
  // exact search where the curve slows inside or backtracks (checked last: only if all else holds).
  double k = 0.0;
  for (std::size_t i = 0; i < count; ++i) k = std::max(k, kappa[i]);
  // An interior local minimum of x' far below its largest value: the curve slows inside. (Small
  // x' at the ends, from a short end leg, is what the end ladders sample.)
  const double max_x1 = *std::max_element(full_x1, full_x1 + full);
  bool exact = false;
  for (std::size_t i = 1; i + 1 < full; ++i)
    if (full_x1[i] <= full_x1[i - 1] && full_x1[i] <= full_x1[i + 1] && !(full_x1[i] > speed_dip_share * max_x1))
      exact = true;
  if (!exact && k <= k_max) {
    const auto abs_k = [&jet](double u) {
      const Jet j = jet(u);
      const double d = j.x1 * j.x1 + j.y1 * j.y1;
      return std::abs(j.x1 * j.y2 - j.y1 * j.x2) / (d * std::sqrt(d));
    };
    const auto d_abs_k = [&jet](double u) {  // sign(k) (N' D - 3/2 N D'): the sign of d|k|/du
      const Jet j = jet(u);
      const double nn = j.x1 * j.y2 - j.y1 * j.x2, n1 = j.x1 * j.y3 - j.y1 * j.x3;
      const double n2 = j.x2 * j.y3 + j.x1 * j.y4 - j.y2 * j.x3 - j.y1 * j.x4;
      const double d = j.x1 * j.x1 + j.y1 * j.y1, d1 = 2 * (j.x1 * j.x2 + j.y1 * j.y2);
      const double d2 = 2 * (j.x2 * j.x2 + j.x1 * j.x3 + j.y2 * j.y2 + j.y1 * j.y3);
      const double sign = nn < 0 ? -1.0 : 1.0;
      return Slope{sign * (n1 * d - 1.5 * nn * d1), sign * (n2 * d - 0.5 * n1 * d1 - 1.5 * nn * d2)};
    };
    for (std::size_t i = 0; i < count && k <= k_max; ++i) {
      const bool local_max = (i == 0 || kappa[i] >= kappa[i - 1]) && (i + 1 == count || kappa[i] >= kappa[i + 1]);
      // The ladders' share also next to them: the first risk node is 8x farther from the end than
      // the last ladder node, and a spike between them may exceed both samples by over 1/0.8.
      const bool ladder = n.ladder[i] || (i > 0 && n.ladder[i - 1]) || (i + 1 < count && n.ladder[i + 1]);
      const double threshold = (ladder ? ladder_refine_share : curvature_refine_share) * k_max;
      if (!local_max || kappa[i] <= threshold) continue;
      k = std::max(k, refine(n.u, i, kappa[i], d_abs_k, abs_k, true));
    }
    // A backwards leg makes the curvature vary faster than the nodes resolve, and slows the curve
    // inside, where it can turn sharply between them.
    const auto sample_between = [&](double lo, double hi, auto& grid, auto& values) {
      const std::size_t intervals = grid.size() - 1;
      for (std::size_t i = 0; i <= intervals; ++i) {
        grid[i] = lo + (hi - lo) * static_cast<double>(i) / static_cast<double>(intervals);
        values[i] = abs_k(grid[i]);
      }
      for (std::size_t i = 1; i < intervals && k <= k_max; ++i) {
        if (values[i] >= values[i - 1] && values[i] >= values[i + 1] && values[i] > curvature_refine_share * k_max)
          k = std::max(k, refine(grid, i, values[i], d_abs_k, abs_k, true));
      }
    };
    if (p.x3 < p.x2 && k <= k_max) {
      std::array<double, backtrack_samples + 1> grid, values;
      sample_between(0.0, 1.0, grid, values);
    }
    for (std::size_t m = 1; p.x3 < p.x2 && m + 1 < full && k <= k_max; ++m) {
      if (!(full_x1[m] <= full_x1[m - 1] && full_x1[m] <= full_x1[m + 1])) continue;
      std::array<double, local_samples + 1> grid, values;
      sample_between(full_u[m - 1], full_u[m + 1], grid, values);
    }
  }
  k /= scale;  // back to 1/m
  if (exact && k <= s_.max_curvature && violation == 0.0) k = AvoidancePath({x0, x5}, p).max_abs_curvature().value;
  violation += excess(k, s_.max_curvature);

  // Q2 mirrors Q1 about the line through the risk: twice Q1's integral.
  const double risk = 2.0 * s_.risk_scale * integral * scale;
  const double min_gap = std::min({gaps[0], gaps[1], gaps[2], gaps[3]});
  const std::array<double, 4> margins = {k / s_.max_curvature - 1.0, heading / s_.max_heading_rad - 1.0,
                                         1.0 - distance / s_.radius_m, -min_gap / (x5 - x0)};
  if (violation > 0.0) return {risk, violation, violation, margins};
  return {risk, 0.0, *std::max_element(margins.begin(), margins.end()), margins};
}

}  // namespace riskpath::detail
