#include "model/detail/path_scorer.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <span>

#include <boost/math/tools/minima.hpp>

#include "model/detail/batch_exp.hpp"
#include "geometry/detail/bernstein.hpp"
#include "geometry/detail/gauss_legendre.hpp"
#include "model/detail/violation.hpp"
#include "riskpath/model/margins.hpp"

namespace riskpath::detail {
namespace {

// Every local maximum of the sampled |k| above a share of the limit is refined to the local
// maximum (see refine): 0.8 among the risk nodes, 0.5 on the coarser end ladders; so are a sampled
// heading and distance within these shares of their limits.
constexpr double curvature_refine_share = 0.8;
constexpr double ladder_refine_share = 0.5;
constexpr double heading_refine_share = 0.9;
constexpr double distance_refine_share = 1.05;
// A sampled extreme past its limit by up to this factor is refined too (a distance, down to the
// radius over it), so that the graded violation and the margins are continuous across the limit:
// a local optimiser that follows them was drawn to candidates whose sampled curvature peak sat
// 1.6e-5 past the limit while the true one was 5% past it.
constexpr double refine_past_limit = 1.25;

// Geometric ladders from the first Gauss-Legendre node towards each end: ratio 8, 9 steps, down
// to ~4e-11, so that a curvature spike of any width above that has a sampled local maximum next
// to it. They sample the curvature only.
constexpr int ladder_steps = 9;
constexpr double ladder_ratio = 0.125;
// Where the curve slows inside (an interior minimum of x' below this share of its largest value)
// it can turn sharply between nodes: there the exact, root-based search decides the curvature
// (when every other limit holds), and Brent's method the heading between the slowest node's
// neighbours. Where its P2 -> P3 leg runs backwards (x3 < x2) the curvature is also sampled on a
// uniform grid of backtrack_samples intervals, and on one of local_samples intervals between the
// neighbours of each slowest risk node (spacing <= ~1/250 in u), before the local maxima are
// refined.
constexpr double speed_dip_share = 0.05;
constexpr int backtrack_samples = 64;  // at most 65: refine() takes up to 64 nodes
constexpr int local_samples = 48;

// The per-window margins (model/fitness.hpp): a window's value is the largest of the samples in
// it, the refined maxima that lie in it, and the values at its two edges, so that it changes
// continuously as a peak moves from one window into the next.
constexpr std::size_t window_edges = margin_windows - 1;  // the inner ones, u = 1/10 ... 9/10
constexpr double half_tan_cap = 1e9;  // tan(heading / 2) at 180 deg, where it is infinite

/// The window of Q1's parameter u in [0, 1] (clamped).
std::size_t window_of(double u) {
  return std::min(margin_windows - 1, static_cast<std::size_t>(std::max(0.0, u) * margin_windows));
}

/// |k| = |x' y'' - y' x''| / |B'|^3 from cross = x' y'' - y' x'' and speed2 = |B'|^2 (|N| / D^(3/2),
/// not N^2 / D^3: squaring a small N would underflow; fuzz_evaluate, issue #7).
double abs_curvature_of(double cross, double speed2, double speed) {
  const double q = std::abs(cross) / (speed2 * speed);
  return speed2 > 0.0 ? q : (cross == 0.0 ? 0.0 : INFINITY);
}

/// The smoothstep's first and second derivatives: y' / h and y'' / h of Q1 at u.
double smoothstep_d1(double u) {
  const double v = 1.0 - u;
  return 30 * u * u * v * v;
}
double smoothstep_d2(double u) {
  const double v = 1.0 - u;
  return 60 * u * v * (1 - 2 * u);
}

/// tan(heading / 2) = |y'| / (|B'| + x'), for the heading margins: smooth and monotone in the
/// heading on [0, 180) deg.
double half_tan(double x1, double y1, double speed) {
  const double den = speed + x1;
  return den > 0.0 ? std::min(std::abs(y1) / den, half_tan_cap) : (y1 == 0.0 && x1 == 0.0 ? 0.0 : half_tan_cap);
}

/// Fit4's order as a margin: the least gap it needs minus the smallest gap, as a share of x5 - x0.
double order_margin(const double (&gaps)[4], double span) {
  return min_gap_share - std::min({gaps[0], gaps[1], gaps[2], gaps[3]}) / span;
}

/// C(n, i) (exact for the small n here).
double binomial(int n, int i) {
  double c = 1.0;
  for (int j = 1; j <= i; ++j) c = c * (n - i + j) / j;
  return c;
}

/// Position and derivatives (by u) of Q1 at u.
struct Jet {
  double x, x1, x2, x3, x4, x5, y, y1, y2, y3, y4, y5;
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

/// A polynomial in power form and its first five derivatives at t.
struct Derivatives {
  double f, f1, f2, f3, f4, f5;
};

[[gnu::always_inline]] inline Derivatives derivatives(const double* c, double t) {
  return {((((c[5] * t + c[4]) * t + c[3]) * t + c[2]) * t + c[1]) * t + c[0],
          (((5 * c[5] * t + 4 * c[4]) * t + 3 * c[3]) * t + 2 * c[2]) * t + c[1],
          ((20 * c[5] * t + 12 * c[4]) * t + 6 * c[3]) * t + 2 * c[2],
          (60 * c[5] * t + 24 * c[4]) * t + 6 * c[3],
          120 * c[5] * t + 24 * c[4],
          120 * c[5]};
}

/// Q1 in Horner form, expanded about the nearer end of [0, 1] (t = u or t = 1 - u) so that
/// derivatives near a vanishing end leg keep their relative accuracy. y = h s(u), the smoothstep,
/// on the global path; from a start state (`general`) y has expansions of its own like x.
struct Quintic {
  Expansion front, back;
  double h;
  bool general = false;
  Expansion y_front{}, y_back{};

  Quintic(const double (&b)[6], double h_)
      : front(power_basis(b[0], b[1], b[2], b[3], b[4], b[5])), back(power_basis(b[5], b[4], b[3], b[2], b[1], b[0])), h(h_) {}
  Quintic(const double (&b)[6], const double (&y)[6]) : Quintic(b, y[5]) {
    general = true;
    y_front = power_basis(y[0], y[1], y[2], y[3], y[4], y[5]);
    y_back = power_basis(y[5], y[4], y[3], y[2], y[1], y[0]);
  }

  /// at(u) where y has expansions of its own (t from the nearer end, as in at()).
  [[gnu::noinline]] Jet general_at(bool from_back, double t) const {
    const auto [x, x1, x2, x3, x4, x5] = derivatives(from_back ? back.c : front.c, t);
    const auto [y, y1, y2, y3, y4, y5] = derivatives(from_back ? y_back.c : y_front.c, t);
    if (!from_back) return {x, x1, x2, x3, x4, x5, y, y1, y2, y3, y4, y5};
    return {x, -x1, x2, -x3, x4, -x5, y, -y1, y2, -y3, y4, -y5};
  }

  Jet at(double u) const {
    const bool from_back = u > 0.5;
    const double t = from_back ? 1.0 - u : u;
    const double* c = from_back ? back.c : front.c;
    if (general) [[unlikely]] return general_at(from_back, t);
    const auto [x, x1, x2, x3, x4, x5] = derivatives(c, t);
    // y = h s(u), s the quintic smoothstep 10u^3 - 15u^4 + 6u^5 (y0..y2 = 0, y3..y5 = h).
    const double s = t * t * t * (10 + t * (-15 + 6 * t));
    const double s1 = 30 * t * t * (1 - t) * (1 - t);
    const double s2 = 60 * t * (1 - t) * (1 - 2 * t);
    const double s3 = 60 * (1 + t * (-6 + 6 * t));
    const double s4 = 720 * t - 360;
    if (!from_back) return {x, x1, x2, x3, x4, x5, h * s, h * s1, h * s2, h * s3, h * s4, 720 * h};
    return {x, -x1, x2, -x3, x4, -x5, h * (1 - s), h * s1, -h * s2, h * s3, -h * s4, 720 * h};  // d/du = -d/dt
  }
};

/// The signed curvature of Q1 (> 0 turning left) at `count` points t from one end, x from the
/// expansion `e` about that end (Quintic::front or back) and y = h s or, where `y` is given, from
/// its expansion about the same end: x' y'' - y' x'' takes the same form from either end (both
/// factors of each product change sign with d/du = -d/dt). One loop without branches, vectorised.
void signed_curvature_at(const Expansion& e, const Expansion* y, double h, const double* __restrict t,
                         std::size_t count, double* __restrict kappa) {
  const double c1 = e.c[1], c2 = 2 * e.c[2], c3 = 3 * e.c[3], c4 = 4 * e.c[4], c5 = 5 * e.c[5];
  if (y) {
    const double g1 = y->c[1], g2 = 2 * y->c[2], g3 = 3 * y->c[3], g4 = 4 * y->c[4], g5 = 5 * y->c[5];
    for (std::size_t i = 0; i < count; ++i) {
      const double ti = t[i];
      const double x1 = (((c5 * ti + c4) * ti + c3) * ti + c2) * ti + c1;
      const double x2 = ((4 * c5 * ti + 3 * c4) * ti + 2 * c3) * ti + c2;
      const double y1 = (((g5 * ti + g4) * ti + g3) * ti + g2) * ti + g1;
      const double y2 = ((4 * g5 * ti + 3 * g4) * ti + 2 * g3) * ti + g2;
      const double d = x1 * x1 + y1 * y1;
      kappa[i] = (x1 * y2 - y1 * x2) / (d * std::sqrt(d));
    }
    return;
  }
  for (std::size_t i = 0; i < count; ++i) {
    const double ti = t[i], ri = 1.0 - ti;
    const double x1 = (((c5 * ti + c4) * ti + c3) * ti + c2) * ti + c1;
    const double x2 = ((4 * c5 * ti + 3 * c4) * ti + 2 * c3) * ti + c2;
    const double y1 = h * (30 * ti * ti * ri * ri), y2 = h * (60 * ti * ri * (1 - 2 * ti));
    const double d = x1 * x1 + y1 * y1;
    kappa[i] = (x1 * y2 - y1 * x2) / (d * std::sqrt(d));
  }
}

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

/// What a step needs of a function v(u) >= 0 at one u: f, a function with the sign of v', with
/// v' = f / w for some w > 0; df = f' and d2f = f'' (Halley steps where known, Newton steps where
/// 0); v; and v_weight = v w, so that the test for settling needs no division.
struct Probe {
  double f, df, d2f, v, v_weight;
};

/// The most extreme of `best` and of value(u) near each node in `at`, which the samples say are
/// local extremes. `probe` gives a Probe at u, `value` gives v(u); `larger` says which way is
/// extreme; `limit` is v's limit, near which the result must match the exact report. Near each
/// node i, Halley (or Newton) steps on f start from the vertex of the parabola through the
/// samples at the nodes i - 1, i and i + 1 (from u[i] where `samples` is null) and must settle
/// inside (u[i-1], u[i+1]) on an extreme of the right kind within a few steps; the nodes step in
/// lockstep, so that their independent steps overlap in the processor. Where a node's steps do
/// not settle, the roots of f in [u[i-1], u[i]] and [u[i], u[i+1]] are bracketed. At most 64 nodes.
template <class P, class V>
double refine(std::span<const double> u, std::span<const std::size_t> at, const double* samples, double best,
              const P& probe, const V& value, bool larger, double limit, double* found = nullptr,
              double* found_u = nullptr) {
  const auto better = [larger](double a, double b) { return larger ? std::max(a, b) : std::min(a, b); };
  // Each node's extreme also goes to found[c], and where it lies to found_u[c] (nodes that find
  // none leave both as they were).
  const auto take = [&](std::size_t c, double v, double at_u) {
    best = better(best, v);
    if (found && better(found[c], v) != found[c]) {
      found[c] = v;
      if (found_u) found_u[c] = at_u;
    }
  };
  double x[64];
  bool open[64];  // still stepping
  std::size_t unsettled = 0, bracket[64];  // indices into `at`
  const std::size_t count = std::min<std::size_t>(at.size(), 64);
  for (std::size_t c = 0; c < count; ++c) {
    const std::size_t i = at[c];
    x[c] = u[i];
    open[c] = i > 0 && i + 1 < u.size();
    if (!open[c]) {
      bracket[unsettled++] = c;
      continue;
    }
    if (samples) {  // vertex of the parabola through the three samples
      const double a = u[i - 1] - u[i], b = u[i + 1] - u[i];
      const double fa = samples[i - 1] - samples[i], fb = samples[i + 1] - samples[i];
      const double den = fa * b - fb * a;
      const double shift = 0.5 * (fa * b * b - fb * a * a) / den;
      if (den != 0.0 && std::abs(shift) < 0.5 * (b - a)) x[c] += shift;
    }
  }
  // Settled when the step is 1e-6 of the node spacing, or when what it would still gain, half
  // the slope times the step (the quadratic model's), is 1e-6 of the value. The value plus that
  // gain is then within ~1e-9 of the extremum (the paper's optimum: 7.5e-10), which is what is
  // taken away from the limit. Within 1e-6 of the limit the value is taken where the step lands,
  // whose distance from the extremum is of the order of the step squared (Newton) or cubed
  // (Halley): there the value is flat and matches the extremum to ~1e-15, as the exact report's
  // does. (The estimate's 1e-10 at the limit put pagmo's champions just outside the exact check.)
  for (int step = 0; step < 4; ++step) {
    for (std::size_t c = 0; c < count; ++c) {
      if (!open[c]) continue;
      const double lo = u[at[c] - 1], hi = u[at[c] + 1];
      const Probe p = probe(x[c]);
      const double next = x[c] - 2 * p.f * p.df / (2 * p.df * p.df - p.f * p.d2f);
      const double half_rise = 0.5 * p.f * (next - x[c]);  // the gain, times w
      const bool toward_extreme = larger ? p.df < 0.0 : p.df > 0.0;  // of this kind
      if (!toward_extreme || !(next > lo && next < hi)) {
        open[c] = false, bracket[unsettled++] = c;
      } else if (std::abs(half_rise) <= 1e-6 * p.v_weight) {
        const double estimate = p.v + p.v * (half_rise / p.v_weight);
        open[c] = false, take(c, std::abs(estimate - limit) > 1e-6 * limit ? estimate : value(next), next);
      } else if (std::abs(next - x[c]) <= 5e-7 * (hi - lo)) {
        open[c] = false, take(c, value(next), next);
      }
      x[c] = next;
    }
  }
  for (std::size_t c = 0; c < count; ++c)
    if (open[c]) bracket[unsettled++] = c;
  const auto slope = [&probe](double at) {
    const Probe p = probe(at);
    return Slope{p.f, p.df};
  };
  for (std::size_t b = 0; b < unsettled; ++b) {
    const std::size_t c = bracket[b], i = at[c];
    const double di = slope(u[i]).f;
    if (di == 0.0) continue;  // stationary at the node itself
    for (std::size_t j : {i - 1, i + 1}) {
      if (j >= u.size()) continue;  // also i - 1 wrapped at i = 0
      const double dj = slope(u[j]).f;
      if ((dj > 0) == (di > 0) || dj == 0.0) continue;
      const double r = j < i ? root_in(slope, u[j], dj, u[i], di) : root_in(slope, u[i], di, u[j], dj);
      take(c, value(r), r);
    }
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

/// The nodes, ascending in u: 0, the lower end ladder, the risk nodes, the upper end ladder, 1.
constexpr std::size_t risk_nodes = PathScorer::risk_nodes;
constexpr std::size_t first_risk = 1 + ladder_steps;
constexpr std::size_t node_count = 2 + risk_nodes + 2 * ladder_steps;
static_assert(node_count % 2 == 0);

/// Basis values at the nodes: b4[i][k] = C(4,i) (1-u)^(4-i) u^i at node k, b3 likewise, s1 and s2
/// the smoothstep's derivatives; b5, the smoothstep s and the weights at the risk nodes only;
/// full_u, u at the risk nodes and the ends, ascending.
struct Nodes {
  std::array<double, node_count> u, s1, s2, s3, share;
  std::array<double, node_count> b4[5], b3[4], b2[3];
  std::array<double, risk_nodes> b5[6], s, weight;
  std::array<double, risk_nodes + 2> full_u;
  std::array<std::size_t, node_count> window;  ///< window_of(u)
  /// The basis at the inner window edges (x' and x'' from b4 and b3, y' and y'' from s1 and s2).
  std::array<double, window_edges> edge_b4[5], edge_b3[4], edge_s1, edge_s2;
};

const Nodes& nodes() {
  // The same for every problem: built once (thread-safe static initialisation).
  static const Nodes table = [] {
    const GaussLegendreRule rule = gauss_legendre(risk_nodes);
    Nodes n;
    n.u.front() = 0.0, n.u.back() = 1.0;
    double t = rule.nodes.front();
    for (std::size_t k = 1; k <= ladder_steps; ++k) {
      t *= ladder_ratio;
      n.u[first_risk - k] = t, n.u[first_risk + risk_nodes - 1 + k] = 1.0 - t;
    }
    for (std::size_t j = 0; j < risk_nodes; ++j) n.u[first_risk + j] = n.full_u[j + 1] = rule.nodes[j];
    n.full_u.front() = 0.0, n.full_u.back() = 1.0;
    for (std::size_t k = 0; k < node_count; ++k) n.window[k] = window_of(n.u[k]);
    const auto basis = [](int degree, int i, double u) {
      return binomial(degree, i) * std::pow(1.0 - u, degree - i) * std::pow(u, i);
    };
    for (std::size_t e = 0; e < window_edges; ++e) {
      const double at = static_cast<double>(e + 1) / static_cast<double>(margin_windows);
      for (int i = 0; i <= 4; ++i) n.edge_b4[i][e] = basis(4, i, at);
      for (int i = 0; i <= 3; ++i) n.edge_b3[i][e] = basis(3, i, at);
      n.edge_s1[e] = smoothstep_d1(at);
      n.edge_s2[e] = smoothstep_d2(at);
    }
    for (std::size_t k = 0; k < node_count; ++k) {
      const double at = n.u[k];
      for (int i = 0; i <= 4; ++i) n.b4[i][k] = basis(4, i, at);
      for (int i = 0; i <= 3; ++i) n.b3[i][k] = basis(3, i, at);
      for (int i = 0; i <= 2; ++i) n.b2[i][k] = basis(2, i, at);
      n.s1[k] = smoothstep_d1(at);
      n.s2[k] = smoothstep_d2(at);
      n.s3[k] = 60 * (1 + at * (-6 + 6 * at));
      // The ladders' share on them and next to them: the first risk node is 8x farther from the end
      // than the last ladder node, and a spike between them may exceed both samples by over 1/0.8.
      const bool by_ladder = k <= first_risk || k + 1 >= first_risk + risk_nodes;
      n.share[k] = by_ladder ? ladder_refine_share : curvature_refine_share;
    }
    for (std::size_t j = 0; j < risk_nodes; ++j) {
      const double at = rule.nodes[j];
      for (int i = 0; i <= 5; ++i) n.b5[i][j] = basis(5, i, at);
      n.s[j] = at * at * at * (10 + at * (-15 + 6 * at));
      n.weight[j] = rule.weights[j];
    }
    return n;
  }();
  return table;
}

/// One candidate at unit scale, for sample_nodes: Bernstein coefficients of x and of its first
/// two derivatives, the apex height h (unit scale and metres), the scale and the risk.
struct NodeInput {
  const double (&b)[6];
  const double (&d1)[5];
  const double (&d2)[4];
  const double (&d3)[3];
  double h, h_m, scale, rx, ry, decay;
  /// From a start state: y's Bernstein coefficients like x's (d1..d3 at unit scale, b_m in
  /// metres); null on the global path, where y = h s.
  const struct GeneralY* y = nullptr;
};

/// y of Q1 from a start state (docs/model.md §2.5), as NodeInput::y: its Bernstein coefficients
/// at unit scale (b) and in metres (b_m), and those of its first three derivatives.
struct GeneralY {
  double b[6], d1[5], d2[4], d3[3], b_m[6];
};

/// Samples at the nodes (see Nodes): at every node x', the speed and |curvature| (at unit
/// scale); at the risk nodes the heading ratio |y'| / x' (infinite where x' <= 0: 90 deg or more),
/// the squared distance (m^2) and the risk integrand's exponential.
struct Samples {
  double kappa[node_count], xd[node_count], speed[node_count];
  double signed_kappa[node_count];  // kappa with the sign of the curvature (> 0 turning left)
  double rising[node_count];        // > 0 where |k| grows with u, < 0 where it falls
  double ratio[risk_nodes], dist2[risk_nodes], decayed[risk_nodes];
  double half_tan[risk_nodes];  // tan(heading / 2)
};

// Branch-free loops, so that they vectorise; where the compiler targets x86-64, also an AVX2
// version chosen at run time. Neither uses FMA (not in the AVX2 target), so both give the same
// bits: each lane does the scalar operations.
// (Clang does not clone function templates: its builds, the fuzz targets', keep the default one.)
template <bool General>
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
[[gnu::target_clones("avx2", "default")]]
#endif
void sample_nodes_of(const Nodes& n, const NodeInput& in, Samples& __restrict out) {
  const double a0 = in.d1[0], a1 = in.d1[1], a2 = in.d1[2], a3 = in.d1[3], a4 = in.d1[4];
  const double c0 = in.d2[0], c1 = in.d2[1], c2 = in.d2[2], c3 = in.d2[3];
  const double e0 = in.d3[0], e1 = in.d3[1], e2 = in.d3[2];
  const double b0 = in.b[0], b1 = in.b[1], b2 = in.b[2], b3 = in.b[3], b4 = in.b[4], b5 = in.b[5];
  const double h = in.h, h_m = in.h_m, scale = in.scale, rx = in.rx, ry = in.ry, decay = in.decay;
  const GeneralY g = General ? *in.y : GeneralY{};
  double yd[node_count];
  for (std::size_t k = 0; k < node_count; ++k) {
    const double x1 = a0 * n.b4[0][k] + a1 * n.b4[1][k] + a2 * n.b4[2][k] + a3 * n.b4[3][k] + a4 * n.b4[4][k];
    const double x2 = c0 * n.b3[0][k] + c1 * n.b3[1][k] + c2 * n.b3[2][k] + c3 * n.b3[3][k];
    const double y1 = General ? g.d1[0] * n.b4[0][k] + g.d1[1] * n.b4[1][k] + g.d1[2] * n.b4[2][k] +
                                    g.d1[3] * n.b4[3][k] + g.d1[4] * n.b4[4][k]
                              : h * n.s1[k];
    const double y2 = General ? g.d2[0] * n.b3[0][k] + g.d2[1] * n.b3[1][k] + g.d2[2] * n.b3[2][k] + g.d2[3] * n.b3[3][k]
                              : h * n.s2[k];
    const double cross = x1 * y2 - y1 * x2;
    const double speed2 = x1 * x1 + y1 * y1, v = std::sqrt(speed2);
    out.kappa[k] = abs_curvature_of(cross, speed2, v);
    out.signed_kappa[k] = std::copysign(out.kappa[k], cross);
    // |k|' has the sign of sign(N) (N' D - 3/2 N D'), N' = x' y''' - y' x''', D' = 2 (x' x'' + y' y'').
    const double x3 = e0 * n.b2[0][k] + e1 * n.b2[1][k] + e2 * n.b2[2][k];
    const double y3 = General ? g.d3[0] * n.b2[0][k] + g.d3[1] * n.b2[1][k] + g.d3[2] * n.b2[2][k] : h * n.s3[k];
    const double slope = (x1 * y3 - y1 * x3) * speed2 - 3.0 * cross * (x1 * x2 + y1 * y2);
    out.rising[k] = cross < 0.0 ? -slope : slope;
    out.xd[k] = x1, yd[k] = y1, out.speed[k] = v;
  }
  double exponent[risk_nodes];
  for (std::size_t j = 0; j < risk_nodes; ++j) {
    const double x1 = out.xd[first_risk + j], y1 = yd[first_risk + j];
    const double q = std::abs(y1) / x1;
    out.ratio[j] = x1 > 0.0 ? q : (y1 == 0.0 && x1 == 0.0 ? 0.0 : INFINITY);
    out.half_tan[j] = half_tan(x1, y1, out.speed[first_risk + j]);
    const double x = b0 * n.b5[0][j] + b1 * n.b5[1][j] + b2 * n.b5[2][j] + b3 * n.b5[3][j] + b4 * n.b5[4][j] +
                     b5 * n.b5[5][j];
    const double y = General ? g.b_m[0] * n.b5[0][j] + g.b_m[1] * n.b5[1][j] + g.b_m[2] * n.b5[2][j] +
                                   g.b_m[3] * n.b5[3][j] + g.b_m[4] * n.b5[4][j] + g.b_m[5] * n.b5[5][j]
                             : h_m * n.s[j];
    const double dx = x * scale - rx, dy = y - ry;
    out.dist2[j] = dx * dx + dy * dy;
    exponent[j] = -decay * std::sqrt(out.dist2[j]);
  }
  batch_exp(exponent, out.decayed);
}

/// sample_nodes_of on the global path (y = h s) and from a start state (in.y set).
void sample_nodes(const Nodes& n, const NodeInput& in, Samples& __restrict out) { sample_nodes_of<false>(n, in, out); }
void sample_nodes_general(const Nodes& n, const NodeInput& in, Samples& __restrict out) {
  sample_nodes_of<true>(n, in, out);
}

/// One candidate's Q1 at unit scale (x and h divided by the scale): the Bernstein coefficients of x
/// and of its first three derivatives, and h.
struct UnitCurve {
  double b[6], d1[5], d2[4], d3[3];
  double h;

  UnitCurve(const AvoidanceParams& p, double x0, double x5, double to_unit)
      : b{x0 * to_unit, p.x1 * to_unit, p.x2 * to_unit, p.x3 * to_unit, p.x4 * to_unit, x5 * to_unit},
        d1{5 * (b[1] - b[0]), 5 * (b[2] - b[1]), 5 * (b[3] - b[2]), 5 * (b[4] - b[3]), 5 * (b[5] - b[4])},
        d2{4 * (d1[1] - d1[0]), 4 * (d1[2] - d1[1]), 4 * (d1[3] - d1[2]), 4 * (d1[4] - d1[3])},
        d3{3 * (d2[1] - d2[0]), 3 * (d2[2] - d2[1]), 3 * (d2[3] - d2[2])},
        h(p.h * to_unit) {}
};

/// GeneralY of Q1 from the ordinates of P0..P2 (`start`, m; start_ordinates) and h.
GeneralY general_y(const std::array<double, 3>& start, double h_m, double to_unit) {
  GeneralY g{{}, {}, {}, {}, {start[0], start[1], start[2], h_m, h_m, h_m}};
  for (int i = 0; i < 6; ++i) g.b[i] = g.b_m[i] * to_unit;
  for (int i = 0; i < 5; ++i) g.d1[i] = 5 * (g.b[i + 1] - g.b[i]);
  for (int i = 0; i < 4; ++i) g.d2[i] = 4 * (g.d1[i + 1] - g.d1[i]);
  for (int i = 0; i < 3; ++i) g.d3[i] = 3 * (g.d2[i + 1] - g.d2[i]);
  return g;
}

/// The risk integral, the largest heading ratio and the smallest squared distance over the risk
/// nodes and the ends.
struct NodeExtremes {
  double integral, max_ratio, min_d2, start_d2;
};

/// NodeExtremes on four independent chains (the sum's order is fixed); which node holds an extreme
/// is looked up only where it is refined. No ratio is NaN; a NaN distance is skipped. At the ends
/// the heading is 0 (y' = 0) and Q1(0) = (x0, 0), Q1(1) = (x5, h), `end_d2` from the risk.
NodeExtremes reduce_nodes(const Nodes& n, const Samples& at, double start_d2, double end_d2) {
  double sum[4] = {}, most[4] = {}, least[4] = {start_d2, start_d2, start_d2, start_d2};
  static_assert(risk_nodes % 4 == 0);
  for (std::size_t i = 0; i < risk_nodes; i += 4)
    for (std::size_t l = 0; l < 4; ++l) {
      const std::size_t j = i + l;
      sum[l] += n.weight[j] * at.decayed[j] * at.speed[first_risk + j];
      most[l] = std::max(most[l], at.ratio[j]);
      least[l] = at.dist2[j] < least[l] ? at.dist2[j] : least[l];
    }
  NodeExtremes e{(sum[0] + sum[1]) + (sum[2] + sum[3]), std::max({most[0], most[1], most[2], most[3]}),
                 std::min({least[0], least[1], least[2], least[3]}), start_d2};
  if (end_d2 < e.min_d2) e.min_d2 = end_d2;
  return e;
}

/// The first node holding an extreme (0 or the last for an end); ties go to the earlier node.
std::size_t first_at(const double* values, double extreme, double at_start) {
  if (extreme == at_start) return 0;
  for (std::size_t j = 0; j < risk_nodes; ++j)
    if (values[j] == extreme) return first_risk + j;
  return node_count - 1;
}

/// Fit2: the largest |heading|, from the sampled largest ratio refined near its limit (the extreme
/// is at an inflection, N = 0), and where P2 -> P3 runs backwards (x3 < x2) the heading where x'
/// dips below zero between the nodes (90 deg or more; 180 on a straight line: fuzz_evaluate found
/// such a dip that no node saw), and where the curve slows inside, its peak near the slowest node
/// (`full_x1`, for_each_slow_node); with the u where it lies.
struct Extreme {
  double value, u;
};

/// Calls f(m) for each interior full node m (`full_x1`: x' at the risk nodes and the ends, at
/// n.full_u) where x' has a local minimum at most speed_dip_share of its largest: where the curve
/// slows inside. (Small x' at the ends, from a short end leg, is what the end ladders sample.)
template <class F>
void for_each_slow_node(const double* full_x1, const F& f) {
  constexpr std::size_t full = risk_nodes + 2;
  const double max_x1 = *std::max_element(full_x1, full_x1 + full);
  for (std::size_t i = 1; i + 1 < full; ++i)
    if (full_x1[i] <= full_x1[i - 1] && full_x1[i] <= full_x1[i + 1] && !(full_x1[i] > speed_dip_share * max_x1)) f(i);
}

Extreme max_heading(const Quintic& q, const Nodes& n, const Samples& at, double max_ratio, bool backwards,
                    const double (&d1)[5], const double* full_x1, double limit) {
  double heading = std::atan(max_ratio);
  const std::size_t node = first_at(at.ratio, max_ratio, 0.0);
  double found = 0.0, found_u = n.u[node];
  const auto abs_heading = [&q](double u) {
    const Jet j = q.at(u);
    return std::atan2(std::abs(j.y1), j.x1);
  };
  if (heading <= refine_past_limit * limit && heading > heading_refine_share * limit && max_ratio < INFINITY) {
    // |heading| changes as sign(y') N / D; on the global path y' = h s' has the sign of h inside.
    const double sign = (q.general ? q.at(n.u[node]).y1 : q.h) < 0 ? -1.0 : 1.0;
    const auto curl = [&q, sign](double u) {
      const Jet j = q.at(u);
      const double nn = sign * (j.x1 * j.y2 - j.y1 * j.x2);  // |heading|' = nn / D
      const double d = j.x1 * j.x1 + j.y1 * j.y1;
      const double heading = std::atan2(std::abs(j.y1), j.x1);
      return Probe{nn, sign * (j.x1 * j.y3 - j.y1 * j.x3), 0.0, heading, heading * d};
    };
    heading = refine(n.u, {&node, 1}, nullptr, heading, curl, abs_heading, true, limit, &found, &found_u);
    if (!(found >= heading)) found_u = n.u[node];  // the sample itself is the largest
  }
  if (backwards && heading <= limit) {
    const double dip = negative_at(d1);
    if (dip >= 0.0) {
      const Jet j = q.at(dip);
      const double there = std::atan2(std::abs(j.y1), std::min(j.x1, -0.0));  // x' < 0 there
      if (there > heading) heading = there, found_u = dip;
    }
  }
  // Where the curve slows inside, |heading| can peak near the slowest point, narrower than the
  // nodes resolve (fuzz_evaluate: a backwards leg, x' positive throughout, a peak at 52 deg
  // between nodes that saw 37): the largest between the slow node's neighbours, by Brent's method.
  if (heading <= limit) {
    for_each_slow_node(full_x1, [&](std::size_t m) {
      const auto [u, negated] = boost::math::tools::brent_find_minima(
          [&abs_heading](double at) { return -abs_heading(at); }, n.full_u[m - 1], n.full_u[m + 1], 26);
      if (-negated > heading) heading = -negated, found_u = u;
    });
  }
  return {heading, found_u};
}

/// |k| and tan(heading / 2) at the inner window edges (unit scale).
struct EdgeValues {
  std::array<double, window_edges> kappa, half_tan;
};

EdgeValues edge_values(const Nodes& n, const double (&d1)[5], const double (&d2)[4], double h, const GeneralY* g) {
  EdgeValues v;
  const auto first = [&n](const double (&c)[5], std::size_t e) {
    return c[0] * n.edge_b4[0][e] + c[1] * n.edge_b4[1][e] + c[2] * n.edge_b4[2][e] + c[3] * n.edge_b4[3][e] +
           c[4] * n.edge_b4[4][e];
  };
  const auto second = [&n](const double (&c)[4], std::size_t e) {
    return c[0] * n.edge_b3[0][e] + c[1] * n.edge_b3[1][e] + c[2] * n.edge_b3[2][e] + c[3] * n.edge_b3[3][e];
  };
  for (std::size_t e = 0; e < window_edges; ++e) {
    const double x1 = first(d1, e), x2 = second(d2, e);
    const double y1 = g ? first(g->d1, e) : h * n.edge_s1[e], y2 = g ? second(g->d2, e) : h * n.edge_s2[e];
    const double cross = x1 * y2 - y1 * x2, speed2 = x1 * x1 + y1 * y1, speed = std::sqrt(speed2);
    v.kappa[e] = abs_curvature_of(cross, speed2, speed);
    v.half_tan[e] = half_tan(x1, y1, speed);
  }
  return v;
}

/// Each edge's value counted in the windows on both sides of it.
void add_edges(std::array<double, margin_windows>& windows, const std::array<double, window_edges>& edges) {
  for (std::size_t e = 0; e < window_edges; ++e) {
    windows[e] = edges[e] > windows[e] ? edges[e] : windows[e];  // NaN is skipped
    windows[e + 1] = edges[e] > windows[e + 1] ? edges[e] : windows[e + 1];
  }
}

/// The largest tan(heading / 2) in each window of u: the sampled ones at the risk nodes, the
/// largest heading where it lies, and the edges'.
std::array<double, margin_windows> window_headings(const Nodes& n, const Samples& at, Extreme heading,
                                                   const EdgeValues& edges) {
  std::array<double, margin_windows> w{};
  for (std::size_t j = 0; j < risk_nodes; ++j) {
    double& in = w[n.window[first_risk + j]];
    in = std::max(in, at.half_tan[j]);
  }
  double& top = w[window_of(heading.u)];
  top = std::max(top, heading.value < std::numbers::pi ? std::min(std::tan(0.5 * heading.value), half_tan_cap) : half_tan_cap);
  add_edges(w, edges.half_tan);
  return w;
}

/// Fit3: the smallest distance to the risk centre `r`, m, from the sampled one refined near the
/// radius (closest where (B - r) . B' changes sign).
double min_distance(const Quintic& q, const Nodes& n, const Samples& at, const NodeExtremes& e, double scale, Vec2 r,
                    double radius) {
  double distance = std::sqrt(e.min_d2);
  if (distance > radius / refine_past_limit && distance < distance_refine_share * radius) {
    const double rx = r.x, ry = r.y;
    const auto approach = [&q, scale, rx, ry](double u) {
      const Jet j = q.at(u);
      const double dx = j.x * scale - rx, dy = j.y * scale - ry;
      // distance' = approach scale / distance: w = distance / scale
      const double d2 = dx * dx + dy * dy;
      return Probe{dx * j.x1 + dy * j.y1, scale * (j.x1 * j.x1 + j.y1 * j.y1) + dx * j.x2 + dy * j.y2, 0.0,
                   std::sqrt(d2), d2 / scale};
    };
    const auto dist = [&q, scale, rx, ry](double u) {
      const Jet j = q.at(u);
      return std::hypot(j.x * scale - rx, j.y * scale - ry);
    };
    const std::size_t node = first_at(at.dist2, e.min_d2, e.start_d2);
    distance = refine(n.u, {&node, 1}, nullptr, distance, approach, dist, false, radius);
  }
  return distance;
}

/// |k| of Q1 at u, at unit scale.
double abs_curvature(const Quintic& q, double u) {
  const Jet j = q.at(u);
  const double d = j.x1 * j.x1 + j.y1 * j.y1;
  return std::abs(j.x1 * j.y2 - j.y1 * j.x2) / (d * std::sqrt(d));
}

/// What refine() needs of |k| at u: f = sign(k) (N' D - 3/2 N D'), with |k|' = f / D^(5/2) and
/// |k| = |N| / D^(3/2).
Probe curvature_probe(const Quintic& q, double u) {
  const Jet j = q.at(u);
  const double nn = j.x1 * j.y2 - j.y1 * j.x2, n1 = j.x1 * j.y3 - j.y1 * j.x3;
  const double n2 = j.x2 * j.y3 + j.x1 * j.y4 - j.y2 * j.x3 - j.y1 * j.x4;
  const double d = j.x1 * j.x1 + j.y1 * j.y1, d1 = 2 * (j.x1 * j.x2 + j.y1 * j.y2);
  const double d2 = 2 * (j.x2 * j.x2 + j.x1 * j.x3 + j.y2 * j.y2 + j.y1 * j.y3);
  const double sign = nn < 0 ? -1.0 : 1.0;
  const double n3 = 2 * (j.x2 * j.y4 - j.y2 * j.x4) + j.x1 * j.y5 - j.y1 * j.x5;
  const double d3 = 2 * (3 * (j.x2 * j.x3 + j.y2 * j.y3) + j.x1 * j.x4 + j.y1 * j.y4);
  return Probe{sign * (n1 * d - 1.5 * nn * d1), sign * (n2 * d - 0.5 * n1 * d1 - 1.5 * nn * d2),
               sign * (n3 * d + 0.5 * n2 * d1 - 2 * n1 * d2 - 1.5 * nn * d3), std::abs(nn) / (d * std::sqrt(d)),
               std::abs(nn) * d};
}

/// The largest |k| of the stretches that turn left (k > 0) and right (k < 0), at unit scale: each
/// is a smooth function of the genes where their maximum is not, for local optimisers that follow
/// the margins.
struct Lobes {
  double left = 0.0, right = 0.0;
  std::array<double, margin_windows> window{};  ///< the largest |k| in each window of u, as found
  double max() const { return std::max(left, right); }
};

/// Fit1's sampled search: every sampled local maximum of |k| above its share of the limit refined
/// to the exact one, in lockstep, each counted in its turning direction.
class CurvatureSearch {
 public:
  CurvatureSearch(const Quintic& q, const Nodes& n, const Samples& at, double k_max)
      : q_(q), n_(n), at_(at), k_max_(k_max) {}

  /// The sampled maxima of both lobes (NaN samples are skipped), and the nodes whose sample
  /// exceeds its refine share of the limit or half of it.
  Lobes sampled() {
    for (std::size_t i = 0; i < node_count; ++i) {
      lobes_.left = std::max(lobes_.left, at_.signed_kappa[i]), lobes_.right = std::max(lobes_.right, -at_.signed_kappa[i]);
      double& w = lobes_.window[n_.window[i]];
      w = at_.kappa[i] > w ? at_.kappa[i] : w;  // NaN samples are skipped
      over_[candidates_] = i, candidates_ += at_.kappa[i] > n_.share[i] * k_max_;
      half_[halves_] = i, halves_ += at_.kappa[i] > ladder_refine_share * k_max_;
    }
    return lobes_;
  }

  /// The sampled maxima refined; where P2 -> P3 runs backwards, the curvature also sampled on a
  /// uniform grid and around each slowest risk node (`full_x1`: x' at the risk nodes and the ends).
  Lobes refined(bool backwards, const double* full_x1) {
    refine_nodes();
    // A backwards leg makes the curvature vary faster than the nodes resolve, and slows the curve
    // inside, where it can turn sharply between them.
    if (backwards && within_reach()) {
      std::array<double, backtrack_samples + 1> grid, values;
      sample_between(0.0, 1.0, grid, values);
    }
    constexpr std::size_t full = risk_nodes + 2;
    for (std::size_t m = 1; backwards && m + 1 < full && within_reach(); ++m) {
      if (!(full_x1[m] <= full_x1[m - 1] && full_x1[m] <= full_x1[m + 1])) continue;
      std::array<double, local_samples + 1> grid, values;
      sample_between(n_.full_u[m - 1], n_.full_u[m + 1], grid, values);
    }
    return lobes_;
  }

 private:
  bool within_reach() const { return lobes_.max() <= refine_past_limit * k_max_; }

  /// Every local maximum in `peaks` refined in one lockstep pass, each then counted in its
  /// turning direction.
  template <class TurnsLeft>
  void refine_lobes(std::span<const double> u, const std::size_t* peaks, std::size_t count, const double* values,
                    const TurnsLeft& turns_left) {
    double found[64], found_u[64];  // refine takes at most 64 nodes
    std::fill(found, found + std::min<std::size_t>(count, 64), 0.0);
    for (std::size_t c = 0; c < std::min<std::size_t>(count, 64); ++c) found_u[c] = u[peaks[c]];
    const Quintic& q = q_;
    refine(u, {peaks, count}, values, 0.0, [&q](double at) { return curvature_probe(q, at); },
           [&q](double at) { return abs_curvature(q, at); }, true, k_max_, found, found_u);
    for (std::size_t c = 0; c < std::min<std::size_t>(count, 64); ++c) {
      double& lobe = turns_left(peaks[c]) ? lobes_.left : lobes_.right;
      lobe = std::max(lobe, found[c]);
      double& w = lobes_.window[window_of(found_u[c])];
      w = std::max(w, found[c]);
    }
  }

  /// The sampled local maxima above their share of the limit, and beside each maximum between two
  /// samples that neither shows as one (|k| rising at one node and falling at the next, either
  /// sample above half the limit) the node with the larger sample: a flat-topped curvature, as
  /// optimal paths have, hid a peak 0.15% past the limit, and the 8x gap between the first
  /// ladder node and the first risk node one 30% above both samples.
  void refine_nodes() {
    const double* kappa = at_.kappa;
    const double* rising = at_.rising;
    std::size_t peaks[node_count], count = 0;
    bool is_peak[node_count] = {};
    for (std::size_t c = 0; c < candidates_; ++c) {
      const std::size_t i = over_[c];
      is_peak[i] = (i == 0 || kappa[i] >= kappa[i - 1]) && (i + 1 == node_count || kappa[i] >= kappa[i + 1]);
      peaks[count] = i;
      count += is_peak[i];
    }
    const auto between = [&](std::size_t i) {  // the interval from node i to node i + 1
      if (!(rising[i] > 0.0 && rising[i + 1] < 0.0) || is_peak[i] || is_peak[i + 1]) return;
      const std::size_t larger = kappa[i] >= kappa[i + 1] ? i : i + 1;
      is_peak[larger] = true;
      peaks[count++] = larger;
    };
    for (std::size_t h = 0; h < halves_; ++h) {  // each interval with a sample above half the limit, once
      const std::size_t i = half_[h];
      if (i > 0 && !(kappa[i - 1] > ladder_refine_share * k_max_)) between(i - 1);
      if (i + 1 < node_count) between(i);
    }
    const double* signed_kappa = at_.signed_kappa;
    refine_lobes(n_.u, peaks, count, kappa, [signed_kappa](std::size_t i) { return signed_kappa[i] > 0.0; });
  }

  /// |k| on a uniform grid over [lo, hi], its local maxima above the refine share refined.
  template <class Grid>
  void sample_between(double lo, double hi, Grid& grid, Grid& values) {
    const std::size_t intervals = grid.size() - 1;
    double t[backtrack_samples + 1], signed_kappa[backtrack_samples + 1];
    std::size_t front = 0;  // the samples at u <= 1/2, from the front expansion; the rest from the back
    for (std::size_t i = 0; i <= intervals; ++i) {
      grid[i] = lo + (hi - lo) * static_cast<double>(i) / static_cast<double>(intervals);
      front += grid[i] <= 0.5;
      t[i] = grid[i] <= 0.5 ? grid[i] : 1.0 - grid[i];
    }
    signed_curvature_at(q_.front, q_.general ? &q_.y_front : nullptr, q_.h, t, front, signed_kappa);
    signed_curvature_at(q_.back, q_.general ? &q_.y_back : nullptr, q_.h, t + front, intervals + 1 - front,
                        signed_kappa + front);
    for (std::size_t i = 0; i <= intervals; ++i) values[i] = std::abs(signed_kappa[i]);
    std::size_t peaks[backtrack_samples], count = 0;
    for (std::size_t i = 1; i < intervals; ++i) {
      peaks[count] = i;
      count += values[i] >= values[i - 1] && values[i] >= values[i + 1] && values[i] > curvature_refine_share * k_max_;
    }
    refine_lobes(grid, peaks, count, values.data(), [&signed_kappa](std::size_t i) { return signed_kappa[i] > 0.0; });
  }

  const Quintic& q_;
  const Nodes& n_;
  const Samples& at_;
  double k_max_;
  Lobes lobes_;
  std::size_t over_[node_count], candidates_ = 0, half_[node_count], halves_ = 0;
};

/// Whether the curve slows inside (for_each_slow_node): then the exact search decides the curvature.
bool slows_inside(const double* full_x1) {
  bool slow = false;
  for_each_slow_node(full_x1, [&slow](std::size_t) { slow = true; });
  return slow;
}

}  // namespace

PathScorer::PathScorer(const ScorerSetup& setup) : s_(setup) {
  const int exponent = unit_exponent(s_.x_mirror - s_.x_start);
  scale_ = std::ldexp(1.0, exponent);
  unit_max_curvature_ = std::ldexp(s_.max_curvature, exponent);
  per_half_tan_ = 1.0 / std::tan(0.5 * s_.max_heading_rad);
  has_start_state_ = !s_.start.on_global_path();
}

/// |d delta / ds| of Q1 at u, per unit length at unit scale (`wheelbase`: L at unit scale):
/// L |M| / (D^3 + L^2 N^2), N = x'y'' - y'x'', D = |B'|^2, M = N' D - 3/2 N D'
/// (BezierCurve::steer_change).
double steer_change_at(const Quintic& q, double u, double wheelbase) {
  const Jet j = q.at(u);
  const double n = j.x1 * j.y2 - j.y1 * j.x2, d = j.x1 * j.x1 + j.y1 * j.y1;
  const double m = (j.x1 * j.y3 - j.y1 * j.x3) * d - 3.0 * n * (j.x1 * j.x2 + j.y1 * j.y2);
  const double w = d * d * d + wheelbase * wheelbase * n * n;
  return w > 0.0 ? wheelbase * std::abs(m) / w : 0.0;
}

/// The largest |d delta / ds| over a quintic, and in each window of u (unit scale).
struct SteerPeaks {
  double most = 0.0;
  std::array<double, margin_windows> window{};

  void take(double u, double value) {
    most = std::max(most, value);
    double& in = window[window_of(u)];
    in = std::max(in, value);
  }
};

/// Each sample of |d delta / ds| in `values` (at `u`, ascending) into `peaks`, and each local
/// maximum above `floor` refined by Brent's method between its neighbours.
void refine_steer_peaks(const Quintic& q, double wheelbase, std::span<const double> u, const double* values,
                        double floor, SteerPeaks& peaks) {
  const std::size_t count = u.size();
  for (std::size_t k = 0; k < count; ++k) {
    peaks.take(u[k], values[k]);
    const bool peak = (k == 0 || values[k] >= values[k - 1]) && (k + 1 == count || values[k] >= values[k + 1]);
    if (!peak || !(values[k] > floor)) continue;
    const double lo = u[k == 0 ? 0 : k - 1], hi = u[k + 1 == count ? k : k + 1];
    const auto [at, negated] =
        boost::math::tools::brent_find_minima([&](double t) { return -steer_change_at(q, t, wheelbase); }, lo, hi, 26);
    peaks.take(at, -negated);
  }
}

/// The largest |d delta / ds| of Q1 at unit scale, and in each window of u with its edges (as the
/// curvature's windows): sampled at the nodes (M is Samples::rising's magnitude, D^3 + L^2 N^2 =
/// D^3 (1 + (L k)^2)), and where P2 -> P3 runs backwards also on a uniform grid of
/// backtrack_samples intervals (the rate varies faster than the nodes resolve there); each
/// sampled local maximum above half of `limit` (at unit scale) refined by Brent's method between
/// its neighbours, so that the margins follow the peaks between the samples.
SteerPeaks max_steer_change(const Quintic& q, const Nodes& n, const Samples& at, bool backwards, double wheelbase,
                            double limit) {
  double value[node_count];
  for (std::size_t k = 0; k < node_count; ++k) {
    const double d = at.speed[k] * at.speed[k], lk = wheelbase * at.kappa[k];
    const double v = wheelbase * std::abs(at.rising[k]) / (d * d * d * (1.0 + lk * lk));
    value[k] = v == v ? v : 0.0;  // NaN (a stop) counts as none: the exact report decides
  }
  SteerPeaks peaks;
  refine_steer_peaks(q, wheelbase, n.u, value, 0.5 * limit, peaks);
  if (backwards) {
    std::array<double, backtrack_samples + 1> grid, grid_value;
    for (std::size_t i = 0; i < grid.size(); ++i) {
      grid[i] = static_cast<double>(i) / backtrack_samples;
      grid_value[i] = steer_change_at(q, grid[i], wheelbase);
    }
    refine_steer_peaks(q, wheelbase, grid, grid_value.data(), 0.5 * limit, peaks);
  }
  std::array<double, window_edges> edges;
  for (std::size_t e = 0; e < window_edges; ++e) {
    const double v = steer_change_at(q, static_cast<double>(e + 1) / static_cast<double>(margin_windows), wheelbase);
    edges[e] = v == v ? v : 0.0;
  }
  add_edges(peaks.window, edges);
  return peaks;
}

/// One quintic's risk integral and extremes (1/m, rad, m, rad/m; the windows' |k| in 1/m and
/// tan(heading / 2)): Q1 on the global path (`g` null; also Q2, its mirror image), or Q1 from a
/// start state (`g`: its y).
struct CurveValues {
  double integral, heading, distance, k, k_left, k_right;
  std::array<double, margin_windows> window_k, headings;
  SteerPeaks steer;  ///< rad/m; all 0 without a steering-rate limit
};

CurveValues curve_values(const ScorerSetup& s, double scale, double unit_k_max, const AvoidanceParams& p,
                         const UnitCurve& c, const GeneralY* g, double outer_violation) {
  const double to_unit = 1.0 / scale, x0 = s.x_start, x5 = s.x_mirror;
  const double rx = s.risk.x, ry = s.risk.y, k_max = unit_k_max;
  const Nodes& n = nodes();
  Samples at;
  const NodeInput in{c.b, c.d1, c.d2, c.d3, c.h, p.h, scale, rx, ry, s.decay, g};
  if (g) sample_nodes_general(n, in, at);
  else sample_nodes(n, in, at);
  const double start_d2 = g ? (x0 - rx) * (x0 - rx) + (g->b_m[0] - ry) * (g->b_m[0] - ry) : (x0 - rx) * (x0 - rx) + ry * ry;
  const NodeExtremes e = reduce_nodes(n, at, start_d2, (x5 - rx) * (x5 - rx) + (p.h - ry) * (p.h - ry));
  // x' at the risk nodes and the ends, ascending u (at n.full_u).
  double full_x1[risk_nodes + 2];
  full_x1[0] = at.xd[0], full_x1[risk_nodes + 1] = at.xd[node_count - 1];
  std::copy(at.xd + first_risk, at.xd + first_risk + risk_nodes, full_x1 + 1);
  const Quintic quintic = g ? Quintic(c.b, g->b) : Quintic(c.b, c.h);
  const bool backwards = p.x3 < p.x2;

  Extreme top_heading = max_heading(quintic, n, at, e.max_ratio, backwards, c.d1, full_x1, s.max_heading_rad);
  if (g && std::abs(s.start.heading_rad) > top_heading.value) top_heading = {std::abs(s.start.heading_rad), 0.0};
  const double heading = top_heading.value;
  const EdgeValues edges = edge_values(n, c.d1, c.d2, c.h, g);
  const std::array<double, margin_windows> headings = window_headings(n, at, top_heading, edges);
  double violation = outer_violation + excess(heading, s.max_heading_rad);
  const double distance = min_distance(quintic, n, at, e, scale, s.risk, s.radius_m);
  violation += clearance_violation(distance, s.radius_m);

  // Fit1: curvature, from every sampled local maximum of |k| refined to the exact one, or from the
  // exact search where the curve slows inside or backtracks (checked last: only if all else holds).
  CurvatureSearch search(quintic, n, at, k_max);
  Lobes lobes = search.sampled();
  const bool exact = slows_inside(full_x1);
  if (!exact && lobes.max() <= refine_past_limit * k_max) lobes = search.refined(backwards, full_x1);
  double k = lobes.max() * to_unit, k_left = lobes.left * to_unit, k_right = lobes.right * to_unit;  // 1/m (to_unit is a power of two)
  std::array<double, margin_windows> window_k = lobes.window;
  add_edges(window_k, edges.kappa);
  for (double& w : window_k) w *= to_unit;
  if (exact && k <= s.max_curvature && violation == 0.0) {
    // The exact maximum belongs to the lobe that turns its way (Q2 mirrors Q1 with the same sign).
    const PathAnchor anchor{x0, x5, g ? s.start : StartState{}};
    const CurveExtremum peak = AvoidancePath(anchor, p).first().max_abs_curvature();
    const Jet j = quintic.at(peak.u);
    const bool peak_left = j.x1 * j.y2 - j.y1 * j.x2 > 0.0;
    k = peak.value;
    (peak_left ? k_left : k_right) = k;
    (peak_left ? k_right : k_left) = std::min(peak_left ? k_right : k_left, k);
    for (double& w : window_k) w = std::min(w, k);
    window_k[window_of(peak.u)] = k;
  }
  SteerPeaks steer;
  if (s.max_steer_change > 0.0) {
    const double wheelbase = s.wheelbase_m * to_unit, limit = s.max_steer_change * scale;  // unit scale
    steer = max_steer_change(quintic, n, at, backwards, wheelbase, limit);
    steer.most *= to_unit;  // rad/m
    for (double& w : steer.window) w *= to_unit;
  }
  return {e.integral, heading, distance, k, k_left, k_right, window_k, headings, steer};
}

Score PathScorer::score(const AvoidanceParams& p) const {
  const double x0 = s_.x_start, x5 = s_.x_mirror;
  const double gaps[] = {p.x1 - x0, p.x2 - p.x1, p.x4 - p.x3, x5 - p.x4};
  const double ordering = ordering_violation(gaps, x5 - x0);
  if (ordering > 0.0 && !nearly_ordered(gaps, x5 - x0)) {  // behind every ordered candidate
    return {0.0, 1.0 + ordering, 1.0 + ordering, {0.0, 0.0, 0.0, 0.0, order_margin(gaps, x5 - x0)}};
  }
  double violation = ordering;
  if (p.h > s_.h_upper || p.h < s_.h_lower) {
    const double bound = p.h > 0 ? s_.h_upper : -s_.h_lower;
    violation += std::max(excess(std::abs(p.h), std::max(bound, 1e-9)), boundary_violation);
  }

  const double to_unit = 1.0 / scale_, scale = scale_;
  const UnitCurve c(p, x0, x5, to_unit);
  CurveValues v = curve_values(s_, scale, unit_max_curvature_, p, c, nullptr, violation);
  if (has_start_state_) {  // Q2 as above; Q1 from the start state
    const std::array<double, 3> start = start_ordinates({x0, x5, s_.start}, p);
    const GeneralY g = general_y(start, p.h, to_unit);
    const CurveValues q1 = curve_values(s_, scale, unit_max_curvature_, p, c, &g, violation);
    v.integral += q1.integral;
    v.heading = std::max(v.heading, q1.heading), v.distance = std::min(v.distance, q1.distance);
    v.k = std::max(v.k, q1.k), v.k_left = std::max(v.k_left, q1.k_left), v.k_right = std::max(v.k_right, q1.k_right);
    v.steer.most = std::max(v.steer.most, q1.steer.most);
    for (std::size_t w = 0; w < margin_windows; ++w) {
      v.window_k[w] = std::max(v.window_k[w], q1.window_k[w]);
      v.headings[w] = std::max(v.headings[w], q1.headings[w]);
      v.steer.window[w] = std::max(v.steer.window[w], q1.steer.window[w]);
    }
  }
  violation += excess(v.heading, s_.max_heading_rad);
  violation += clearance_violation(v.distance, s_.radius_m);
  const double k = v.k, k_left = v.k_left, k_right = v.k_right, heading = v.heading, distance = v.distance;
  const std::array<double, margin_windows>& window_k = v.window_k;
  const std::array<double, margin_windows>& headings = v.headings;
  violation += excess(k, s_.max_curvature);
  double steer_margin = -1.0;  // none without a steering-rate limit
  if (s_.max_steer_change > 0.0) {
    violation += excess(v.steer.most, s_.max_steer_change);
    steer_margin = v.steer.most / s_.max_steer_change - 1.0;
  }

  // On the global path Q2 mirrors Q1 about the line through the risk: twice Q1's integral.
  const double risk = has_start_state_ ? s_.risk_scale * v.integral * scale : 2.0 * s_.risk_scale * v.integral * scale;
  const double per_k_max = 1.0 / s_.max_curvature;
  Margins margins = {k_left * per_k_max - 1.0, k_right * per_k_max - 1.0, heading / s_.max_heading_rad - 1.0,
                     1.0 - distance / s_.radius_m, order_margin(gaps, x5 - x0)};
  for (std::size_t w = 0; w < margin_windows; ++w) {
    margins[first_curvature_window + w] = window_k[w] * per_k_max - 1.0;
    margins[first_heading_window + w] = headings[w] * per_half_tan_ - 1.0;
  }
  margins[steer_rate_margin] = steer_margin;
  for (std::size_t w = 0; w < margin_windows; ++w)
    margins[first_steer_window + w] = s_.max_steer_change > 0.0 ? v.steer.window[w] / s_.max_steer_change - 1.0 : -1.0;
  if (violation > 0.0) return {risk, violation, violation, margins};
  return {risk, 0.0, *std::max_element(margins.begin(), margins.end()), margins};
}

}  // namespace riskpath::detail
