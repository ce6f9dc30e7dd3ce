#include "riskpath/geometry/bezier.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <utility>

#include <boost/math/tools/minima.hpp>

#include "geometry/detail/bernstein.hpp"
#include "geometry/detail/quadrature.hpp"
#include "riskpath/error.hpp"

namespace riskpath {
namespace {

using detail::Bernstein;

std::vector<Vec2> hodograph(const std::vector<Vec2>& p) {
  const int n = static_cast<int>(p.size()) - 1;
  std::vector<Vec2> d;
  d.reserve(n);
  for (int i = 0; i < n; ++i) d.push_back(static_cast<double>(n) * (p[i + 1] - p[i]));
  return d;
}

// Bernstein evaluation sum_i C(n,i) (1-u)^(n-i) u^i P_i, in the numerically stable form
// (1-u)^n sum_i C(n,i) (u/(1-u))^i P_i for u <= 1/2 and its mirror for u > 1/2.
Vec2 bernstein_point(const std::vector<Vec2>& p, double u) {
  const int n = static_cast<int>(p.size()) - 1;
  if (n < 0) return {};
  if (n == 0) return p[0];
  const bool mirror = u > 0.5;
  const double t = mirror ? 1.0 - u : u;
  const double s = 1.0 - t;
  const double ratio = t / s;
  Vec2 acc{};
  double coeff = 1.0;  // C(n, i) ratio^i
  for (int i = 0; i <= n; ++i) {
    const Vec2& q = mirror ? p[n - i] : p[i];
    acc = acc + coeff * q;
    coeff = coeff * ratio * (n - i) / (i + 1);
  }
  return std::pow(s, n) * acc;
}

Bernstein component(const std::vector<Vec2>& p, double Vec2::*axis) {
  Bernstein c;
  c.reserve(p.size());
  for (const Vec2& q : p) c.push_back(q.*axis);
  return c;
}

// Numerator of the curvature, x'y'' - y'x'', in Bernstein form.
Bernstein curvature_numerator(const std::vector<Vec2>& d1, const std::vector<Vec2>& d2) {
  const Bernstein x1 = component(d1, &Vec2::x), y1 = component(d1, &Vec2::y);
  const Bernstein x2 = component(d2, &Vec2::x), y2 = component(d2, &Vec2::y);
  return detail::bernstein_combine(1.0, detail::bernstein_product(x1, y2), -1.0, detail::bernstein_product(y1, x2));
}

// Squared speed x'^2 + y'^2 in Bernstein form.
Bernstein squared_speed(const std::vector<Vec2>& d1) {
  const Bernstein x1 = component(d1, &Vec2::x), y1 = component(d1, &Vec2::y);
  return detail::bernstein_combine(1.0, detail::bernstein_product(x1, x1), 1.0, detail::bernstein_product(y1, y1));
}

// The unit-scale exponent of the largest coordinate offset |P_i - P_0| (0 for a point curve).
int shape_exponent(const std::vector<Vec2>& p) {
  double extent = 0.0;
  for (const Vec2& q : p) extent = std::max({extent, std::abs(q.x - p[0].x), std::abs(q.y - p[0].y)});
  return detail::unit_exponent(extent);
}

// The control points of the same polynomial on [a, b], 0 <= a < b <= 1 (de Casteljau twice).
std::vector<Vec2> restricted(std::vector<Vec2> p, double a, double b) {
  const std::size_t n = p.size();
  // Keep the part on [0, b]: the left points of the split at b.
  std::vector<Vec2> left(n);
  for (std::size_t level = 0; level < n; ++level) {
    left[level] = p[0];
    for (std::size_t i = 0; i + 1 < n - level; ++i) p[i] = (1.0 - b) * p[i] + b * p[i + 1];
  }
  // Then the part on [a / b, 1] of that: the right points of the split at a / b.
  const double t = a / b;
  for (std::size_t level = 0; level < n; ++level) {
    p[n - 1 - level] = left[n - 1 - level];
    for (std::size_t i = 0; i + 1 < n - level; ++i) left[i] = (1.0 - t) * left[i] + t * left[i + 1];
  }
  return p;
}

// The critical points of |k| = |N| / D^(3/2) on [0, 1], N = curvature_numerator, D =
// squared_speed: the roots of N' D - 3/2 N D' (degree 4n - 6).
std::vector<double> curvature_critical_points(const Bernstein& num, const Bernstein& den) {
  return detail::bernstein_roots(
      detail::bernstein_combine(1.0, detail::bernstein_product(detail::bernstein_derivative(num), den), -1.5,
                                detail::bernstein_product(num, detail::bernstein_derivative(den))));
}

template <class F>
CurveExtremum best_of(const std::vector<double>& candidates, const F& value, bool maximise) {
  CurveExtremum best{0.0, value(0.0)};
  auto consider = [&](double u) {
    const double v = value(u);
    if (std::isnan(v)) return;
    if (std::isnan(best.value) || (maximise ? v > best.value : v < best.value)) best = {u, v};
  };
  consider(1.0);
  for (double u : candidates) consider(u);
  return best;
}

}  // namespace

BezierCurve::BezierCurve(std::vector<Vec2> control_points) : points_(std::move(control_points)) {
  if (points_.size() < 2) throw Error("BezierCurve: needs at least 2 control points (degree >= 1)");
  for (const Vec2& p : points_) {
    require_finite("BezierCurve control point x", p.x);
    require_finite("BezierCurve control point y", p.y);
  }
  // The hodographs of the control points divided by a power of two (exactly): curvature and
  // heading are computed at unit scale, where products of derivatives neither underflow (a curve a
  // few 1e-304 m long, found by fuzzing, issue #7) nor overflow.
  const int exponent = shape_exponent(points_);
  scale_ = std::ldexp(1.0, exponent);
  std::vector<Vec2> unit = points_;
  for (Vec2& q : unit) q = {std::ldexp(q.x, -exponent), std::ldexp(q.y, -exponent)};
  d1_ = hodograph(unit);
  if (d1_.size() >= 2) d2_ = hodograph(d1_);
  if (d2_.size() >= 2) d3_ = hodograph(d2_);
}

Vec2 BezierCurve::point(double u) const { return bernstein_point(points_, u); }
Vec2 BezierCurve::derivative(double u) const { return scale_ * bernstein_point(d1_, u); }
Vec2 BezierCurve::second_derivative(double u) const {
  return d2_.empty() ? Vec2{} : scale_ * bernstein_point(d2_, u);
}
double BezierCurve::speed(double u) const { return norm(derivative(u)); }

double BezierCurve::curvature(double u) const {
  const Vec2 d = bernstein_point(d1_, u);
  const Vec2 dd = d2_.empty() ? Vec2{} : bernstein_point(d2_, u);
  const double num = cross(d, dd);
  const double speed2 = dot(d, d);
  if (speed2 == 0.0) {
    return num == 0.0 ? 0.0 : std::copysign(std::numeric_limits<double>::infinity(), num);
  }
  return num / (speed2 * std::sqrt(speed2)) / scale_;
}

double BezierCurve::heading(double u) const {
  const Vec2 d = bernstein_point(d1_, u);
  return std::atan2(d.y, d.x);
}

double BezierCurve::arc_length(double u0, double u1) const {
  return detail::integrate([this](double u) { return speed(u); }, u0, u1, 1e-13);
}

// Moves (u, length_at_u) forward or back to where the arc length from 0 equals s: safeguarded
// Newton within the bracket [lo, 1], integrating only the step between successive iterates.
void BezierCurve::advance_to_length(double s, double lo, double total, double& u, double& length_at_u) const {
  double hi = 1.0;
  for (int it = 0; it < 60; ++it) {
    const double f = length_at_u - s;
    if (std::abs(f) <= 1e-12 * std::max(1.0, total)) break;
    (f > 0.0 ? hi : lo) = u;
    const double v = speed(u);
    double next = v > 0.0 ? u - f / v : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    length_at_u += (next > u ? 1.0 : -1.0) * arc_length(std::min(u, next), std::max(u, next));
    u = next;
  }
}

double BezierCurve::parameter_at_length(double s) const {
  const double total = arc_length();
  if (s <= 0.0) return 0.0;
  if (s >= total) return 1.0;
  double u = s / total;
  double length_at_u = arc_length(0.0, u);
  advance_to_length(s, 0.0, total, u, length_at_u);
  return u;
}

std::vector<ArcSample> BezierCurve::sample_by_arc_length(double spacing, double first_s) const {
  require_greater("spacing", spacing, 0.0);
  require_at_least("first_s", first_s, 0.0);
  const double total = arc_length();
  const auto count = static_cast<std::size_t>(std::floor(std::max(0.0, total - first_s) / spacing));
  std::vector<ArcSample> samples;
  samples.reserve(count + 2);
  // March along the curve, each inversion starting from the previous sample.
  double u = 0.0;
  double length_at_u = 0.0;
  for (std::size_t i = 0; i <= count; ++i) {
    const double s = first_s + static_cast<double>(i) * spacing;
    if (s > total) break;
    advance_to_length(s, u, total, u, length_at_u);
    samples.push_back({s, u});
  }
  if (samples.empty() || total - samples.back().s > 1e-9 * std::max(1.0, total)) samples.push_back({total, 1.0});
  return samples;
}

BezierCurve BezierCurve::derivative_curve() const {
  if (degree() < 2) throw Error("BezierCurve::derivative_curve: needs degree >= 2");
  std::vector<Vec2> d1 = d1_;
  for (Vec2& q : d1) q = scale_ * q;
  return BezierCurve(std::move(d1));
}

CurveExtremum BezierCurve::max_abs_curvature() const {
  if (d2_.empty()) return {0.0, 0.0};
  const Bernstein den = squared_speed(d1_);
  std::vector<double> candidates = curvature_critical_points(curvature_numerator(d1_, d2_), den);
  // Where the curve nearly stops (speed^2 at an interior minimum below near_stop_share of its
  // largest coefficient) |k| spikes in a sliver of u narrower than the accuracy of those global
  // coefficients (a 1e-9 m/u dip in the sweep, issue #7): the critical points are searched again on
  // ever narrower intervals around the minimum, from the hodographs re-expanded there.
  constexpr double near_stop_share = 1e-6;
  const double den_max = *std::max_element(den.begin(), den.end());
  const auto speed2 = [this](double u) {
    const Vec2 d = bernstein_point(d1_, u);
    return dot(d, d);
  };
  // speed^2 >= its smallest coefficient (convex hull): with none below the share, no near stop.
  std::vector<double> slowest;
  if (*std::min_element(den.begin(), den.end()) < near_stop_share * den_max)
    slowest = detail::bernstein_roots(detail::bernstein_derivative(den));
  for (double u0 : slowest) {
    if (!(speed2(u0) < near_stop_share * den_max)) continue;
    // The minimum from the speed itself (golden section), more accurate than the root of D'.
    double a = std::max(0.0, u0 - 1e-2), b = std::min(1.0, u0 + 1e-2);
    const double r = 0.5 * (3.0 - std::sqrt(5.0));
    for (int it = 0; it < 80; ++it) {
      const double c = a + r * (b - a), d = b - r * (b - a);
      if (speed2(c) < speed2(d)) b = d;
      else a = c;
    }
    const double centre = 0.5 * (a + b);
    for (double half = 1.0 / 16; half > 1e-12; half /= 8) {
      const double lo = std::max(0.0, centre - half), hi = std::min(1.0, centre + half);
      const std::vector<Vec2> d1 = restricted(d1_, lo, hi);
      for (double t : curvature_critical_points(curvature_numerator(d1, restricted(d2_, lo, hi)), squared_speed(d1)))
        candidates.push_back(lo + (hi - lo) * t);
    }
  }
  return best_of(candidates, [this](double u) { return std::abs(curvature(u)); }, true);
}

CurveExtremum BezierCurve::max_abs_heading() const {
  // heading' = N / D: extrema of the heading at inflections; |heading| also peaks at pi where the
  // curve runs backwards through y' = 0.
  std::vector<double> candidates;
  if (!d2_.empty()) candidates = detail::bernstein_roots(curvature_numerator(d1_, d2_));
  const std::vector<double> reversals = detail::bernstein_roots(component(d1_, &Vec2::y));
  candidates.insert(candidates.end(), reversals.begin(), reversals.end());
  // A curve on a straight line (y' = 0 everywhere, e.g. h = 0) has no inflections, yet runs
  // backwards (heading pi) where x' < 0: the minima of x' (x'' = 0) find that (issue #7).
  if (!d2_.empty()) {
    const std::vector<double> slowest = detail::bernstein_roots(component(d2_, &Vec2::x));
    candidates.insert(candidates.end(), slowest.begin(), slowest.end());
  }
  return best_of(candidates, [this](double u) { return std::abs(heading(u)); }, true);
}

double BezierCurve::steer_change(double u, double wheelbase_m) const {
  // At unit scale (lengths / scale_): with N = x'y'' - y'x'', D = |B'|^2, k = N / D^(3/2) and
  // dk/ds = (N' D - 3/2 N D') / D^3, so L dk/ds / (1 + (L k)^2) = L M / (D^3 + L^2 N^2) with
  // M = N' D - 3/2 N D'; back in metres it is divided by scale_ once.
  const Vec2 d = bernstein_point(d1_, u);
  const Vec2 dd = d2_.empty() ? Vec2{} : bernstein_point(d2_, u);
  const Vec2 ddd = d3_.empty() ? Vec2{} : bernstein_point(d3_, u);
  const double length = wheelbase_m / scale_;
  const double n = cross(d, dd), speed2 = dot(d, d);
  const double m = cross(d, ddd) * speed2 - 3.0 * n * dot(d, dd);
  const double w = speed2 * speed2 * speed2 + length * length * n * n;
  if (!(w > 0.0)) return std::numeric_limits<double>::quiet_NaN();
  return length * m / w / scale_;
}

CurveExtremum BezierCurve::max_abs_steer_change(double wheelbase_m) const {
  const auto value = [&](double u) { return std::abs(steer_change(u, wheelbase_m)); };
  constexpr int uniform = 256, ladder = 40;
  std::vector<double> grid;
  for (int k = ladder; k >= 1; --k) grid.push_back(std::ldexp(1.0, -k) / uniform);
  for (int i = 0; i <= uniform; ++i) grid.push_back(static_cast<double>(i) / uniform);
  for (int k = 1; k <= ladder; ++k) grid.push_back(1.0 - std::ldexp(1.0, -k) / uniform);
  std::sort(grid.begin(), grid.end());
  grid.insert(grid.begin(), 0.0);
  std::vector<double> values(grid.size());
  for (std::size_t i = 0; i < grid.size(); ++i) values[i] = value(grid[i]);
  std::vector<double> candidates;
  for (std::size_t i = 1; i + 1 < grid.size(); ++i) {
    if (!(values[i] >= values[i - 1] && values[i] >= values[i + 1])) continue;
    const auto [u, negated] = boost::math::tools::brent_find_minima([&](double t) { return -value(t); }, grid[i - 1],
                                                                    grid[i + 1], std::numeric_limits<double>::digits / 2);
    candidates.push_back(-negated > values[i] ? u : grid[i]);
  }
  return best_of(candidates, value, true);  // (the ends too)
}

CurveExtremum BezierCurve::min_distance_to(Vec2 p) const {
  // Critical points of |B - p|^2 are the roots of (B - p) . B'.
  std::vector<Vec2> shifted = points_;
  for (Vec2& q : shifted) q = q - p;
  const Bernstein f = detail::bernstein_combine(
      1.0, detail::bernstein_product(component(shifted, &Vec2::x), component(d1_, &Vec2::x)),
      1.0, detail::bernstein_product(component(shifted, &Vec2::y), component(d1_, &Vec2::y)));
  return best_of(detail::bernstein_roots(f), [this, p](double u) { return distance(point(u), p); }, false);
}

Vec2 de_casteljau(const std::vector<Vec2>& control_points, double u) {
  std::vector<Vec2> work = control_points;
  for (std::size_t level = 1; level < work.size(); ++level)
    for (std::size_t i = 0; i + level < work.size(); ++i) work[i] = (1.0 - u) * work[i] + u * work[i + 1];
  return work.empty() ? Vec2{} : work[0];
}

}  // namespace riskpath
