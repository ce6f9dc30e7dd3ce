#include "riskpath/model/chain_fitness.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

#include <boost/math/tools/minima.hpp>
#include <fmt/format.h>

#include "geometry/detail/gauss_legendre.hpp"
#include "model/detail/violation.hpp"
#include "riskpath/error.hpp"
#include "riskpath/units.hpp"

namespace riskpath {
namespace {

// The score's margin layout (ChainFitness::score).
constexpr std::size_t margin_groups = 8;
constexpr std::size_t first_curvature = 0, first_heading = 8, first_clearance = 16, order_slot = 24, steer_slot = 25;
static_assert(steer_slot + 1 == chain_margins);
static_assert(start_corridor_margin == chain_margins);
constexpr int grid_intervals = 64;  // uniform samples of each segment for its limits
constexpr int risk_nodes = 24;      // Gauss-Legendre nodes of each segment for the risk
// Risks closer than this along the global path share a knot, as a share of the vehicle's least
// turning radius 1 / k_max: between two knots that close, any change of offset turns far past k_max.
constexpr double knot_merge_turning_share = 0.25;
// The first knot lies at least this many times sin|start heading| / k_max along the global path.
constexpr double first_knot_turn_room = 3.0;
// From a start off the global path, the exit may be at least this many least turning radii
// 1 / k_max long, and this many times h / tan(max heading) for the widest offset h the knots can
// reach (the paper's segment shape, shares 0.1 and 0.45, is steepest at its middle, 5/3 h / L:
// DetourReach; here with a fifth to spare), however near the last knot is: a vehicle that replans
// on its avoidance curve has come part of the way to the risk, and the rest of its own path
// returns over the span it came by.
constexpr double start_exit_radii = 4.0;
constexpr double start_exit_run_per_rise = 2.0;
// A segment whose speed |B'| dips below this share of its largest on the grid slows inside: its
// curvature can spike between grid points, which a grid of fine_intervals samples.
constexpr double speed_dip_share = 0.05;
constexpr int fine_intervals = 1024;
// The ladders towards each end of a segment, as distances in u from it: the end itself, then
// 1/128 of u halved 12 times (the last ~1.9e-6), in increasing order, then one grid step.
constexpr std::array<double, 15> ladder_rungs = [] {
  std::array<double, 15> r{};
  for (std::size_t i = 1; i <= 13; ++i) r[i] = 0.5 / grid_intervals / static_cast<double>(1u << (13 - i));
  r[14] = 1.0 / grid_intervals;
  return r;
}();
constexpr double ladder_refine_share = 0.8;  // a ladder's largest |k| from this share of k_max is refined
constexpr double margin_buffer = 1e-7;  // added to every margin COBYLA follows (a share of its limit)
constexpr double margin_cap = 1e6;      // the largest margin the score gives (a share of its limit)
constexpr double road_buffer = 1e-4;    // along a road: the score's limits this share inside the report's

/// A quintic's x or y in the power basis, c[0] + c[1] u + ... + c[5] u^5, from its Bernstein
/// coefficients.
struct Poly5 {
  double c[6];
  explicit Poly5(const double (&b)[6]) {
    constexpr double binomial[6][6] = {{1}, {1, 1}, {1, 2, 1}, {1, 3, 3, 1}, {1, 4, 6, 4, 1}, {1, 5, 10, 10, 5, 1}};
    for (int k = 0; k <= 5; ++k) {
      double sum = 0.0;
      for (int i = 0; i <= k; ++i) sum += ((k - i) % 2 ? -1.0 : 1.0) * binomial[k][i] * b[i];
      c[k] = binomial[5][k] * sum;
    }
  }
  /// Value and first three derivatives at u.
  void at(double u, double (&v)[4]) const {
    v[0] = ((((c[5] * u + c[4]) * u + c[3]) * u + c[2]) * u + c[1]) * u + c[0];
    v[1] = (((5 * c[5] * u + 4 * c[4]) * u + 3 * c[3]) * u + 2 * c[2]) * u + c[1];
    v[2] = ((20 * c[5] * u + 12 * c[4]) * u + 6 * c[3]) * u + 2 * c[2];
    v[3] = (60 * c[5] * u + 24 * c[4]) * u + 6 * c[3];
  }
};

/// One segment's limits at u: |k|, tan(|heading| / 2) and |d delta / ds| (0 without a wheelbase),
/// with |B'|^2 and the point.
struct Local {
  double k, half_tan, steer, speed2;
  Vec2 at;  ///< the point, m
};

/// The limits' quantities at one u of the curve (x(u), y(u)), from a = x and b = y with their
/// first three u-derivatives.
Local local_of(const double (&a)[4], const double (&b)[4], double wheelbase) {
  const double d = a[1] * a[1] + b[1] * b[1], n = a[1] * b[2] - b[1] * a[2];
  const double speed = std::sqrt(d);
  Local l{std::abs(n) / (d * speed), 0.0, 0.0, d, {a[0], b[0]}};
  const double den = speed + a[1];
  l.half_tan = den > 0.0 ? std::abs(b[1]) / den : (b[1] == 0.0 && a[1] == 0.0 ? 0.0 : 1e300);
  if (wheelbase > 0.0) {  // docs/model.md §3.4
    const double dn = a[1] * b[3] - b[1] * a[3], dd = 2.0 * (a[1] * a[2] + b[1] * b[2]);
    const double m = dn * d - 1.5 * n * dd;
    l.steer = std::abs(wheelbase * m / (d * d * d + wheelbase * wheelbase * n * n));
  }
  return l;
}

/// The same of a curve given in a road's Frenet frame (x = s, y = d), in the plane (§13).
Local local_on(const Road& road, const double (&a)[4], const double (&b)[4], double wheelbase) {
  FrenetJet jet;
  std::copy(a, a + 4, jet.s), std::copy(b, b + 4, jet.d);
  const CartesianJet c = road.map(jet);
  Local l{std::abs(c.curvature), c.half_tan, 0.0, c.speed * c.speed, c.position};
  if (wheelbase > 0.0)
    l.steer = std::abs(wheelbase * c.curvature_rate / (1.0 + wheelbase * wheelbase * c.curvature * c.curvature));
  return l;
}

/// One segment of the chain, in the path frame, or in a road's Frenet frame where `road` is set.
struct Segment {
  Poly5 x, y;
  const Road* road = nullptr;
  Local local(double u, double wheelbase) const {
    double a[4], b[4];
    x.at(u, a), y.at(u, b);
    Local l = road ? local_on(*road, a, b, wheelbase) : local_of(a, b, wheelbase);
    if (!(l.k == l.k)) l.k = 1e300;  // a stop (B' = 0): a cusp
    if (!(l.steer == l.steer)) l.steer = 1e300;
    return l;
  }
  /// The point at u and |dP/du|, in the plane.
  std::pair<Vec2, double> point(double u) const {
    double a[4], b[4];
    x.at(u, a), y.at(u, b);
    if (!road) return {{a[0], b[0]}, std::sqrt(a[1] * a[1] + b[1] * b[1])};
    const Local l = local_on(*road, a, b, 0.0);
    return {l.at, std::sqrt(l.speed2)};
  }
};

Segment segment_of(const std::vector<Vec2>& p, const Road* road) {
  double bx[6], by[6];
  for (int i = 0; i < 6; ++i) bx[i] = p[i].x, by[i] = p[i].y;
  return {Poly5(bx), Poly5(by), road};
}

/// The largest f on [a, b] by Brent's method, f unimodal there, at most 100 probes; `at_least`
/// where no probe is larger. Its tolerance is about 3e-8 |u| + 7.5e-9 in u, fine against a grid's
/// brackets (a few hundredths or thousandths of u wide); where the bracket is narrower than 1e-4
/// (a ladder's, near an end: down to ~4e-6), it is searched as a share of the bracket, to about
/// 4e-8 of its width. A NaN probe counts as the least.
template <class F>
double max_between(const F& f, double a, double b, double at_least) {
  constexpr double narrow = 1e-4;
  const double width = b - a, scale = width < narrow ? width : 1.0, from = width < narrow ? a : 0.0;
  const auto negated = [&](double s) {
    const double v = f(from + s * scale);
    return v == v ? -v : INFINITY;
  };
  std::uintmax_t probes = 100;
  const auto best = boost::math::tools::brent_find_minima(negated, (a - from) / scale, (b - from) / scale,
                                                          std::numeric_limits<double>::digits / 2, probes);
  return std::max(at_least, -best.second);
}

/// The peak of f over [0, 1] from `values` on the uniform grid: every local maximum within
/// lobe_share of the largest (and from `refine_from`, where given) refined between its neighbours
/// (a lower sample may sit beside the higher peak, up to a few per cent on a curvature lobe).
template <class F>
double peak_of(const std::vector<double>& values, const F& f, double lobe_share = 0.9, double refine_from = -INFINITY) {
  const int intervals = static_cast<int>(values.size()) - 1;
  const double h = 1.0 / intervals, top = *std::max_element(values.begin(), values.end());
  const double least = std::max(lobe_share * top, refine_from);
  double best = top;
  for (int j = 0; j <= intervals; ++j) {
    const double v = values[j];
    if (!(v >= least) || (j > 0 && v < values[j - 1]) || (j < intervals && v < values[j + 1])) continue;
    best = max_between(f, std::max(0, j - 1) * h, std::min(intervals, j + 1) * h, best);
  }
  return best;
}

/// Fit4's gaps of a segment's shares: p1 - 0, p2 - p1, p4 - p3 and 1 - p4.
std::array<double, 4> share_gaps(const SegmentShape& q) { return {q.p1, q.p2 - q.p1, q.p4 - q.p3, 1.0 - q.p4}; }

std::size_t group_of(std::size_t i, std::size_t count) { return count <= margin_groups ? i : i * margin_groups / count; }

/// The longest exit, m, from a start off the global path at `offset_m` (start_exit_radii,
/// start_exit_run_per_rise), or the last knot's distance where that is farther; the widest offset
/// a knot can reach is |offset_m| + x tan(max heading), or its bound where nearer (a corridor).
double off_path_exit_m(const std::vector<double>& knot_x, const Bounds& bounds, double offset_m, double tan_heading,
                       double k_max) {
  double widest_m = 0.0;
  for (std::size_t i = 0; i < knot_x.size(); ++i) {
    const double bound_m = std::max(bounds.upper[i], -bounds.lower[i]);
    widest_m = std::max(widest_m, std::min(bound_m, std::abs(offset_m) + knot_x[i] * tan_heading));
  }
  return std::max({knot_x.back(), start_exit_radii / k_max, start_exit_run_per_rise * widest_m / tan_heading});
}

}  // namespace

ChainFitness::ChainFitness(const PlanningProblem& problem) : problem_(problem), k_max_(0.0) {
  validate(problem);
  k_max_ = riskpath::max_curvature(problem.vehicle);
  for (const RiskPoint& r : problem.risks) {
    radius_.push_back(keep_out_m(r, problem.vehicle));
    field_scale_.push_back(RiskField(r, radius_.back(), problem.risk_distance).value(r.position));
  }
  std::vector<double> xs;
  for (const RiskPoint& r : problem.risks) xs.push_back(along_m(problem, r.position));
  std::sort(xs.begin(), xs.end());
  const double merge = knot_merge_turning_share / k_max_;
  // Clusters of risks spanning at most `merge`, each at its members' mean abscissa.
  for (std::size_t i = 0, count = 0, first = 0; i < xs.size(); ++i) {
    if (i > 0 && xs[i] - xs[first] <= merge) {
      ++count;
      knot_x_.back() += (xs[i] - knot_x_.back()) / static_cast<double>(count);
    } else {
      knot_x_.push_back(xs[i]), count = 1, first = i;
    }
  }
  const StartState& state = problem.start_state;
  // A start heading psi from the global path turns back to the first knot's 0 within k_max in no
  // less than sin|psi| / k_max along it: the knots before that (with room to change the
  // curvature, first_knot_turn_room) give way to one there, and those it would leave closer than
  // `merge` behind it too.
  const double turn = first_knot_turn_room * std::sin(std::abs(state.heading_rad)) / k_max_;
  if (turn > knot_x_.front()) {
    std::erase_if(knot_x_, [&](double x) { return x <= turn + merge; });
    knot_x_.insert(knot_x_.begin(), turn);
  }
  start_ = {state.heading_rad, state.curvature};
  if (problem.road) start_.road_curvature = problem.road->at(0.0).curvature, start_.road_curvature_rate = problem.road->at(0.0).curvature_rate;
  // Within the heading limit from the start's offset (on a straight road: exactly; along a bend, as
  // the road's own offset d grows about as fast).
  const double tan_heading = std::tan(problem.vehicle.max_heading_rad);
  for (double x : knot_x_) {
    bounds_.lower.push_back(problem.corridor ? -problem.corridor->right_m : state.offset_m - x * tan_heading);
    bounds_.upper.push_back(problem.corridor ? problem.corridor->left_m : state.offset_m + x * tan_heading);
  }
  for (std::size_t s = 0; s <= knot_x_.size(); ++s)
    for (int i = 0; i < 4; ++i) bounds_.lower.push_back(0.0), bounds_.upper.push_back(1.0);
  // The exit: back on the global path within the last knot's distance (from any start off the
  // global path, as simulate's replans are, at least as far as it may need to turn back), and on a
  // road before its end.
  double exit_max = state.on_global_path() ? knot_x_.back()
                                           : off_path_exit_m(knot_x_, bounds_, state.offset_m, tan_heading, k_max_);
  if (problem.road) exit_max = std::min(exit_max, problem.road->end_s() - knot_x_.back());
  bounds_.lower.push_back(detail::min_gap_share * knot_x_.back());  // validate() leaves room past the last risk
  bounds_.upper.push_back(exit_max);
}

double ChainFitness::corridor_excess(Vec2 p) const {
  return std::max(p.y - problem_.corridor->left_m, -problem_.corridor->right_m - p.y);
}

double ChainFitness::field_at(Vec2 p) const {
  double field = 0.0;
  for (std::size_t r = 0; r < problem_.risks.size(); ++r) {
    const Vec2 d = p - problem_.risks[r].position;
    field += field_scale_[r] * std::exp(-problem_.risks[r].decay * std::sqrt(d.x * d.x + d.y * d.y));
  }
  return field;
}

ChainParams ChainFitness::to_params(const std::vector<double>& g) const {
  const std::size_t k = knot_x_.size();
  if (g.size() != bounds_.dimension())
    throw Error(fmt::format("genes: {} values given, the chain past {} knots has {}", g.size(), k, bounds_.dimension()));
  ChainParams p;
  p.offsets_m.assign(g.begin(), g.begin() + static_cast<std::ptrdiff_t>(k));
  for (std::size_t s = 0; s <= k; ++s) {
    const double* q = g.data() + k + 4 * s;
    p.shapes.push_back({q[0], q[1], q[2], q[3]});
  }
  p.exit_length_m = g.back();
  return p;
}

std::vector<double> ChainFitness::to_genes(const ChainParams& p) const {
  std::vector<double> g = p.offsets_m;
  for (const SegmentShape& s : p.shapes) g.insert(g.end(), {s.p1, s.p2, s.p3, s.p4});
  g.push_back(p.exit_length_m);
  return g;
}

std::vector<Knot> ChainFitness::knots(const ChainParams& p) const {
  if (p.offsets_m.size() != knot_x_.size() || p.shapes.size() != knot_x_.size() + 1)
    throw Error(fmt::format("chain: {} offsets and {} shapes given; the problem has {} knots (one offset each) and {} "
                            "segments", p.offsets_m.size(), p.shapes.size(), knot_x_.size(), knot_x_.size() + 1));
  std::vector<Knot> knots{{0.0, problem_.start_state.offset_m}};
  for (std::size_t i = 0; i < knot_x_.size(); ++i) knots.push_back({knot_x_[i], p.offsets_m[i]});
  knots.push_back({knot_x_.back() + p.exit_length_m, 0.0});
  return knots;
}

KnotChain ChainFitness::chain(const ChainParams& p) const {
  if (!(p.exit_length_m > 0.0) || !std::isfinite(p.exit_length_m))
    throw_field_error("exit_length_m", p.exit_length_m, "must be > 0 and finite: the path rejoins the global path past the last risk");
  return KnotChain(knots(p), p.shapes, start_);
}

Evaluation ChainFitness::evaluate(const ChainParams& params) const {
  Evaluation e;
  const KnotChain c = chain(params);
  const Vehicle& vehicle = problem_.vehicle;
  PathMetrics& m = e.metrics;
  const auto broken = [&](const char* limit, double value, double bound, double graded) {
    e.violations.push_back({limit, value, bound});
    e.violation += graded;
  };
  // Fit4 per segment, on its shares.
  for (std::size_t s = 0; s < params.shapes.size(); ++s) {
    const std::array<double, 4> g = share_gaps(params.shapes[s]);
    const double gaps[] = {g[0], g[1], g[2], g[3]};
    const double ordering = detail::ordering_violation(gaps, 1.0);
    const double span = c.knots()[s + 1].x_m - c.knots()[s].x_m;
    if (ordering > 0.0) broken("ordering", *std::min_element(g.begin(), g.end()) * span, detail::min_gap_share * span, ordering);
  }
  for (std::size_t i = 0; i < params.offsets_m.size(); ++i) {
    const double h = params.offsets_m[i], bound = h > 0 ? bounds_.upper[i] : -bounds_.lower[i];
    if (h > bounds_.upper[i] || h < bounds_.lower[i])
      broken("corridor", std::abs(h), bound, std::max(detail::excess(std::abs(h), std::max(bound, 1e-9)), detail::boundary_violation));
  }
  if (holds_start_in_corridor()) {  // the first segment's P1 and P2 (P0 is the vehicle's)
    const std::vector<Vec2>& first = c.segments().front().control_points();
    const double e1 = corridor_excess(first[1]), e2 = corridor_excess(first[2]);
    const Vec2 worst = e1 >= e2 ? first[1] : first[2];
    if (std::max(e1, e2) > 0.0) {
      const double bound = worst.y > 0.0 ? problem_.corridor->left_m : problem_.corridor->right_m;
      broken("corridor", std::abs(worst.y), bound,
             std::max(detail::excess(std::abs(worst.y), std::max(bound, 1e-9)), detail::boundary_violation));
    }
  }
  std::vector<double> distances(problem_.risks.size());
  if (problem_.road) {
    dense_report(c, m, distances);
  } else {
    m.length_m = c.length();
    m.max_curvature = c.max_abs_curvature().value;
    m.max_heading_rad = c.max_abs_heading().value;
    m.max_steer_rate_rad_s = vehicle.speed_mps * c.max_abs_steer_change(vehicle.wheelbase_m).value;
    m.risk = 0.0;
    for (std::size_t i = 0; i < problem_.risks.size(); ++i) {
      const RiskPoint& r = problem_.risks[i];
      distances[i] = c.min_distance_to(r.position).value;
      const RiskField field(r, radius_[i], problem_.risk_distance);
      for (const BezierCurve& q : c.segments()) m.risk += field.path_risk(q);
    }
  }
  m.travel_time_s = m.length_m / vehicle.speed_mps;
  m.max_lateral_accel_mps2 = lateral_accel(vehicle, m.max_curvature);
  if (!(m.max_curvature <= k_max_)) broken("max_curvature", m.max_curvature, k_max_, detail::excess(m.max_curvature, k_max_));
  if (!(m.max_heading_rad <= vehicle.max_heading_rad))
    broken("max_heading", to_deg(m.max_heading_rad), to_deg(vehicle.max_heading_rad),
           detail::excess(m.max_heading_rad, vehicle.max_heading_rad));
  if (vehicle.max_steer_rate_rad_s && !(m.max_steer_rate_rad_s <= *vehicle.max_steer_rate_rad_s))
    broken("max_steer_rate", to_deg(m.max_steer_rate_rad_s), to_deg(*vehicle.max_steer_rate_rad_s),
           detail::excess(m.max_steer_rate_rad_s, *vehicle.max_steer_rate_rad_s));
  // Fit3 for every risk; min_distance_m is the distance to the risk whose circle is nearest.
  double least_room = INFINITY;
  for (std::size_t i = 0; i < problem_.risks.size(); ++i) {
    const double radius = radius_[i], d = distances[i];
    if (!(d - radius >= least_room)) least_room = d - radius, m.min_distance_m = d;
    if (!(d > radius)) {
      broken("min_distance", d, radius, detail::clearance_violation(d, radius));
      if (problem_.risks.size() > 1) e.violations.back().risk = static_cast<int>(i);
    }
  }
  return e;
}

void ChainFitness::dense_report(const KnotChain& chain, PathMetrics& m, std::vector<double>& distances) const {
  static const detail::GaussLegendreRule rule = detail::gauss_legendre(risk_nodes);
  // The integrand has a kink at every step of the road's table (its curvature is linear in each),
  // ~0.1 m apart: 64 pieces of Gauss-Legendre keep the risk within ~1e-7 of a converged integral,
  // where 16 left 1.5e-6 (the chain sweep, seed 1, scenario 73).
  constexpr int intervals = 2048, risk_pieces = 64;
  const Vehicle& vehicle = problem_.vehicle;
  const double wheelbase = vehicle.wheelbase_m;
  std::fill(distances.begin(), distances.end(), INFINITY);
  m = PathMetrics{};
  double k_top = 0.0, t_top = 0.0, steer_top = 0.0;
  std::vector<double> k(intervals + 1), t(intervals + 1), st(intervals + 1), room(intervals + 1);
  for (std::size_t g = 0; g < chain.shapes().size(); ++g) {
    const Segment seg = segment_of(chain.segments()[g].control_points(), road());
    for (int j = 0; j <= intervals; ++j) {
      const Local l = seg.local(static_cast<double>(j) / intervals, wheelbase);
      k[j] = l.k, t[j] = l.half_tan, st[j] = l.steer;
    }
    const auto at = [&](double u) { return seg.local(u, wheelbase); };
    k_top = std::max(k_top, peak_of(k, [&](double u) { return at(u).k; }, 0.5));
    t_top = std::max(t_top, peak_of(t, [&](double u) { return at(u).half_tan; }, 0.5));
    steer_top = std::max(steer_top, peak_of(st, [&](double u) { return at(u).steer; }, 0.5));
    for (std::size_t r = 0; r < distances.size(); ++r) {
      const auto closeness = [&](double u) { return -distance(seg.point(u).first, problem_.risks[r].position); };
      for (int j = 0; j <= intervals; ++j) room[j] = closeness(static_cast<double>(j) / intervals);
      distances[r] = std::min(distances[r], -peak_of(room, closeness, 1.0));
    }
    for (int piece = 0; piece < risk_pieces; ++piece) {
      for (std::size_t n = 0; n < rule.nodes.size(); ++n) {
        const auto [p, speed] = seg.point((piece + rule.nodes[n]) / risk_pieces);
        m.length_m += rule.weights[n] * speed / risk_pieces;
        m.risk += rule.weights[n] * field_at(p) * speed / risk_pieces;
      }
    }
  }
  m.max_curvature = k_top;
  m.max_heading_rad = 2.0 * std::atan(t_top);
  m.max_steer_rate_rad_s = vehicle.speed_mps * steer_top;
}

Score ChainFitness::score(const std::vector<double>& genes) const {
  static const detail::GaussLegendreRule rule = detail::gauss_legendre(risk_nodes);
  const ChainParams p = to_params(genes);
  const Vehicle& vehicle = problem_.vehicle;
  Score s;
  s.margins.fill(-1.0);
  double violation = 0.0;
  // Order: the least share gap of any segment, as a margin and a graded violation.
  double order = -INFINITY;
  for (const SegmentShape& q : p.shapes) {
    const std::array<double, 4> g = share_gaps(q);
    const double gaps[] = {g[0], g[1], g[2], g[3]};
    order = std::max(order, detail::min_gap_share - *std::min_element(g.begin(), g.end()));
    violation += detail::ordering_violation(gaps, 1.0);
  }
  s.margins[order_slot] = order;
  for (std::size_t i = 0; i < p.offsets_m.size(); ++i)
    if (p.offsets_m[i] > bounds_.upper[i] || p.offsets_m[i] < bounds_.lower[i]) violation += 1.0;

  const std::vector<Knot> knots = this->knots(p);
  // Along a road the sampled limits can miss the dense report's by ~1e-5 (the road's curvature
  // rate steps at its vertices); the score keeps road_buffer inside every limit there.
  const double inside = problem_.road ? 1.0 - road_buffer : 1.0;
  const double k_limit = k_max_ * inside;
  const double half_tan_limit = std::tan(0.5 * vehicle.max_heading_rad) * inside;
  const double wheelbase = vehicle.max_steer_rate_rad_s ? vehicle.wheelbase_m : 0.0;
  const double steer_limit = vehicle.max_steer_rate_rad_s ? inside * *vehicle.max_steer_rate_rad_s / vehicle.speed_mps : 0.0;
  std::vector<double> room2(problem_.risks.size(), INFINITY);  // least squared distance, per risk
  double k_all = 0.0, heading_all = 0.0, steer_all = 0.0, risk = 0.0;
  std::vector<double> k(grid_intervals + 1), t(grid_intervals + 1), st(grid_intervals + 1);
  const std::size_t segments = p.shapes.size();
  for (std::size_t g = 0; g < segments; ++g) {
    const std::vector<Vec2> points = segment_control_points(knots[g], knots[g + 1], p.shapes[g], g == 0 ? &start_ : nullptr);
    if (g == 0 && holds_start_in_corridor()) {
      const double beyond = std::max(corridor_excess(points[1]), corridor_excess(points[2]));
      s.margins[start_corridor_margin] = beyond / std::max(1.0, problem_.corridor->left_m + problem_.corridor->right_m);
      if (beyond > 0.0) violation += 1.0;
    }
    const Segment seg = segment_of(points, road());
    double min_speed2 = INFINITY, max_speed2 = 0.0;
    for (int j = 0; j <= grid_intervals; ++j) {
      const Local l = seg.local(static_cast<double>(j) / grid_intervals, wheelbase);
      k[j] = l.k, t[j] = l.half_tan, st[j] = l.steer;
      min_speed2 = std::min(min_speed2, l.speed2), max_speed2 = std::max(max_speed2, l.speed2);
      for (std::size_t r = 0; r < room2.size(); ++r) {
        const Vec2 d = l.at - problem_.risks[r].position;
        room2[r] = std::min(room2[r], d.x * d.x + d.y * d.y);
      }
    }
    const auto k_at = [&](double u) { return seg.local(u, wheelbase).k; };
    double seg_k = peak_of(k, k_at);
    double seg_t = peak_of(t, [&](double u) { return seg.local(u, wheelbase).half_tan; });
    // The steering rate along a road steps at each step of its table (the road's curvature rate
    // is constant in each): a lobe at every sample, refined only where it nears the limit.
    double seg_s = wheelbase > 0.0
                       ? peak_of(st, [&](double u) { return seg.local(u, wheelbase).steer; }, 0.9, 0.8 * steer_limit)
                       : 0.0;
    const auto take = [&](const Local& l) { seg_k = std::max(seg_k, l.k), seg_t = std::max(seg_t, l.half_tan), seg_s = std::max(seg_s, l.steer); };
    // Ladders towards both ends, where a short end leg turns the curve within a grid step; and a
    // fine grid where the curve slows inside, where it turns sharply between grid points (its
    // largest curvature refined as above).
    for (const bool at_end : {false, true}) {
      // Each rung taken; the largest |k| on them refined between its neighbours where it reaches
      // 0.8 k_max (the grid refines only its lobes within 10% of its largest sample, and a peak
      // inside its first step had passed 2.8% over the limit).
      const auto k_from_end = [&](double d) { return k_at(at_end ? 1.0 - d : d); };
      std::size_t top = 0;
      double top_k = -1.0;
      for (std::size_t r = 0; r < ladder_rungs.size(); ++r) {
        const Local l = seg.local(at_end ? 1.0 - ladder_rungs[r] : ladder_rungs[r], wheelbase);
        take(l);
        if (l.k > top_k) top_k = l.k, top = r;
      }
      if (top_k >= ladder_refine_share * k_limit && top > 0 && top + 1 < ladder_rungs.size())
        seg_k = max_between(k_from_end, ladder_rungs[top - 1], ladder_rungs[top + 1], seg_k);
    }
    if (!(min_speed2 > speed_dip_share * speed_dip_share * max_speed2)) {
      int fine_top = 0;
      double fine_k = -1.0;
      for (int j = 0; j < fine_intervals; ++j) {
        const Local l = seg.local((j + 0.5) / fine_intervals, wheelbase);
        take(l);
        if (l.k > fine_k) fine_k = l.k, fine_top = j;
      }
      seg_k = max_between(k_at, static_cast<double>(fine_top) / fine_intervals, (fine_top + 1.0) / fine_intervals, seg_k);
    }
    const std::size_t slot = group_of(g, segments);
    s.margins[first_curvature + slot] = std::max(s.margins[first_curvature + slot], seg_k / k_limit - 1.0);
    s.margins[first_heading + slot] = std::max(s.margins[first_heading + slot], seg_t / half_tan_limit - 1.0);
    k_all = std::max(k_all, seg_k), heading_all = std::max(heading_all, seg_t), steer_all = std::max(steer_all, seg_s);
    for (std::size_t n = 0; n < rule.nodes.size(); ++n) {
      const auto [at, speed] = seg.point(rule.nodes[n]);
      risk += rule.weights[n] * field_at(at) * speed;
    }
  }
  for (std::size_t r = 0; r < room2.size(); ++r) {
    const double radius = radius_[r] / inside, d = std::sqrt(room2[r]);
    const std::size_t slot = first_clearance + group_of(r, room2.size());
    s.margins[slot] = std::max(s.margins[slot], 1.0 - d / radius);
    violation += detail::clearance_violation(d, radius);
  }
  violation += detail::excess(k_all, k_limit) + detail::excess(heading_all, half_tan_limit);
  if (wheelbase > 0.0) {
    s.margins[steer_slot] = steer_all / steer_limit - 1.0;
    violation += detail::excess(steer_all, steer_limit);
  }
  s.objective = risk;
  s.violation = violation;
  // COBYLA approaches a limit from either side; margin_buffer inside, its answer stays within
  // what the exact report checks (the limits themselves decide the violation).
  // Capped at margin_cap: a cusp's 1e300 would overflow COBYLA's linear algebra into NaN.
  for (double& m : s.margins) m = std::min(m + margin_buffer, margin_cap);
  s.margin = violation > 0.0 ? violation : *std::max_element(s.margins.begin(), s.margins.end());
  return s;
}

}  // namespace riskpath
