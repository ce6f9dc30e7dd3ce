#include "riskpath/geometry/road.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "geometry/detail/gauss_legendre.hpp"
#include "riskpath/geometry/geo.hpp"
#include "riskpath/error.hpp"
#include "riskpath/units.hpp"

namespace riskpath {
namespace {

constexpr double table_step = 0.1;           // m between table entries
constexpr double min_vertex_gap_m = 1e-3;    // consecutive vertices at least this far apart
constexpr double max_turn_rad = to_rad(150.0);  // at one vertex
constexpr double max_road_length_m = 20000;  // 200 000 table entries

/// A natural cubic spline through (t_i, v_i): second derivatives 0 at both ends.
class Spline {
 public:
  Spline(const std::vector<double>& t, const std::vector<double>& v) : t_(t), v_(v), m_(t.size(), 0.0) {
    const std::size_t n = t.size();
    if (n < 3) return;  // a line
    // Thomas algorithm on the tridiagonal system for the inner second derivatives.
    std::vector<double> c(n, 0.0), r(n, 0.0);
    for (std::size_t i = 1; i + 1 < n; ++i) {
      const double h0 = t[i] - t[i - 1], h1 = t[i + 1] - t[i];
      const double rhs = 6.0 * ((v[i + 1] - v[i]) / h1 - (v[i] - v[i - 1]) / h0);
      const double diag = 2.0 * (h0 + h1) - h0 * c[i - 1];
      c[i] = h1 / diag;
      r[i] = (rhs - h0 * r[i - 1]) / diag;
    }
    for (std::size_t i = n - 2; i >= 1; --i) m_[i] = r[i] - c[i] * m_[i + 1];
  }

  /// Value and first two derivatives at t in interval i (t_i <= t <= t_{i+1}).
  void at(std::size_t i, double t, double (&out)[3]) const {
    const double h = t_[i + 1] - t_[i], a = (t_[i + 1] - t) / h, b = (t - t_[i]) / h;
    const double m0 = m_[i], m1 = m_[i + 1];
    out[0] = a * v_[i] + b * v_[i + 1] + ((a * a * a - a) * m0 + (b * b * b - b) * m1) * h * h / 6.0;
    out[1] = (v_[i + 1] - v_[i]) / h + ((1.0 - 3.0 * a * a) * m0 + (3.0 * b * b - 1.0) * m1) * h / 6.0;
    out[2] = a * m0 + b * m1;
  }

 private:
  std::vector<double> t_, v_, m_;
};

/// The angle a - b, in (-pi, pi].
double angle_between(double a, double b) { return std::remainder(a - b, 2.0 * std::numbers::pi); }

/// Cubic Hermite on [0, 1] of values p0, p1 with derivatives m0, m1 (per unit of tau).
double hermite(double p0, double p1, double m0, double m1, double tau) {
  const double t2 = tau * tau, t3 = t2 * tau;
  return (2 * t3 - 3 * t2 + 1) * p0 + (t3 - 2 * t2 + tau) * m0 + (-2 * t3 + 3 * t2) * p1 + (t3 - t2) * m1;
}

}  // namespace

Vec2 RoadPoint::tangent() const { return {std::cos(heading_rad), std::sin(heading_rad)}; }
Vec2 RoadPoint::normal() const { return {-std::sin(heading_rad), std::cos(heading_rad)}; }

Road::Road(const std::vector<Vec2>& vertices, Vec2 origin, const char* field) : table_step_m_(table_step) {
  if (vertices.size() < 2) throw Error(fmt::format("{}: {} points given, at least 2 are needed", field, vertices.size()));
  std::vector<double> t{0.0}, xs, ys;
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    const Vec2 v = vertices[i];
    if (!std::isfinite(v.x) || !std::isfinite(v.y)) throw Error(fmt::format("{}[{}]: not a finite point", field, i));
    xs.push_back(v.x), ys.push_back(v.y);
    if (i == 0) continue;
    const double gap = distance(v, vertices[i - 1]);
    if (!(gap >= min_vertex_gap_m))
      throw Error(fmt::format("{}[{}]: {:.3g} m from the point before; consecutive points at least {} m apart", field, i,
                              gap, min_vertex_gap_m));
    t.push_back(t.back() + gap);
    if (i + 1 < vertices.size()) {
      const Vec2 in = v - vertices[i - 1], out = vertices[i + 1] - v;
      const double turn = std::abs(std::atan2(cross(in, out), dot(in, out)));
      if (turn > max_turn_rad)
        throw Error(fmt::format("{}[{}]: the road turns by {:.4g} deg there; at most 150", field, i,
                                to_deg(turn)));
    }
  }
  if (!(t.back() <= max_road_length_m))
    throw Error(fmt::format("{}: a road of {:.6g} m; at most {} m", field, t.back(), max_road_length_m));
  const Spline x(t, xs), y(t, ys);
  const detail::GaussLegendreRule rule = detail::gauss_legendre(5);
  // Arc length along each spline interval, by Gauss-Legendre on sub-steps of the table step.
  struct Knot {
    std::size_t interval;
    double t, s;
  };
  const auto speed = [&](std::size_t i, double at) {
    double a[3], b[3];
    x.at(i, at, a), y.at(i, at, b);
    return std::hypot(a[1], b[1]);
  };
  const auto length = [&](std::size_t i, double from, double to) {
    double sum = 0.0;
    for (std::size_t n = 0; n < rule.nodes.size(); ++n) sum += rule.weights[n] * speed(i, from + rule.nodes[n] * (to - from));
    return sum * (to - from);
  };
  std::vector<Knot> knots{{0, 0.0, 0.0}};
  for (std::size_t i = 0; i + 1 < t.size(); ++i) {
    const int steps = std::max(1, static_cast<int>(std::ceil((t[i + 1] - t[i]) / (0.5 * table_step))));
    for (int k = 1; k <= steps; ++k) {
      const double at = t[i] + (t[i + 1] - t[i]) * k / steps;
      knots.push_back({i, at, knots.back().s + length(i, knots.back().t, at)});
    }
  }
  const double total = knots.back().s;
  table_step_m_ = total / std::ceil(total / table_step);  // a whole number of steps end to end
  std::size_t j = 1;
  double previous_heading = 0.0;
  for (int e = 0;; ++e) {
    const double target = std::min(e * table_step_m_, total);
    while (j + 1 < knots.size() && knots[j].s < target) ++j;
    const Knot& a = knots[j - 1];
    const Knot& b = knots[j];
    const std::size_t i = b.interval;
    const double from = a.interval == i ? a.t : t[i];
    double at = from + (b.t - from) * std::clamp((target - a.s) / std::max(b.s - a.s, 1e-300), 0.0, 1.0);
    for (int newton = 0; newton < 3; ++newton) at = std::clamp(at - (a.s + length(i, from, at) - target) / speed(i, at), from, b.t);
    double px[3], py[3];
    x.at(i, at, px), y.at(i, at, py);
    const double v2 = px[1] * px[1] + py[1] * py[1];
    double heading = std::atan2(py[1], px[1]);
    if (e > 0) heading = previous_heading + angle_between(heading, previous_heading);  // unwrapped
    previous_heading = heading;
    const double k = (px[1] * py[2] - py[1] * px[2]) / (v2 * std::sqrt(v2));
    table_.push_back({{px[0], py[0]}, heading, k});
    max_abs_curvature_ = std::max(max_abs_curvature_, std::abs(k));
    if (target >= total || e * table_step_m_ >= total * (1.0 - 1e-12)) break;
  }
  end_s_ = total;
  begin_s_ = 0.0;
  const double origin_s = project(origin).x;  // on the table as built, s from the first vertex
  begin_s_ = -origin_s, end_s_ = total - origin_s;
}

Road Road::rebased(double s_m) const {
  const RoadPoint o = at(s_m);
  const PlaneFrame frame{o.position, o.heading_rad};
  Road r = *this;
  for (Entry& e : r.table_) {
    e.position = frame.to_path(e.position);
    e.heading_rad -= o.heading_rad;
  }
  r.begin_s_ -= s_m, r.end_s_ -= s_m;
  return r;
}

RoadPoint Road::at(double s) const {
  const double last = static_cast<double>(table_.size() - 1) * table_step_m_;
  const double r = s - begin_s_;
  if (r <= 0.0 || r >= last) {
    const Entry& e = r <= 0.0 ? table_.front() : table_.back();
    const double past = r <= 0.0 ? r : r - last;
    RoadPoint p{e.position, e.heading_rad, 0.0, 0.0};
    p.position = e.position + past * p.tangent();
    p.curvature = past == 0.0 ? e.curvature : 0.0;
    return p;
  }
  const std::size_t k = std::min(static_cast<std::size_t>(r / table_step_m_), table_.size() - 2);
  const double tau = r / table_step_m_ - static_cast<double>(k), h = table_step_m_;
  const Entry& a = table_[k];
  const Entry& b = table_[k + 1];
  RoadPoint p;
  p.position = {hermite(a.position.x, b.position.x, h * std::cos(a.heading_rad), h * std::cos(b.heading_rad), tau),
                hermite(a.position.y, b.position.y, h * std::sin(a.heading_rad), h * std::sin(b.heading_rad), tau)};
  p.heading_rad = hermite(a.heading_rad, b.heading_rad, h * a.curvature, h * b.curvature, tau);
  p.curvature = a.curvature + tau * (b.curvature - a.curvature);
  p.curvature_rate = (b.curvature - a.curvature) / h;
  return p;
}

std::size_t Road::nearest_entry(Vec2 p, std::size_t first, std::size_t last) const {
  std::size_t nearest = first;
  double best = INFINITY;
  for (std::size_t k = first; k <= last; ++k) {
    const Vec2 d = table_[k].position - p;
    const double d2 = dot(d, d);
    if (d2 < best) best = d2, nearest = k;
  }
  return nearest;
}

Vec2 Road::project(Vec2 p) const { return project_from(p, nearest_entry(p, 0, table_.size() - 1)); }

Vec2 Road::project(Vec2 p, double s_near, double window_m) const {
  const double step = table_step_m_, last = static_cast<double>(table_.size() - 1);
  const auto entry = [&](double s) { return static_cast<std::size_t>(std::clamp(std::floor((s - begin_s_) / step), 0.0, last)); };
  const std::size_t first = entry(s_near - window_m), end = entry(s_near + window_m);
  const std::size_t nearest = nearest_entry(p, first, end);
  // At an edge of the window (not of the table) the nearest entry may lie beyond it: all of them.
  if ((nearest == first && first > 0) || (nearest == end && end + 1 < table_.size())) return project(p);
  return project_from(p, nearest);
}

Vec2 Road::project_from(Vec2 p, std::size_t nearest) const {
  // Golden section on the squared distance over the table steps either side.
  const auto d2 = [&](double s) {
    const Vec2 d = at(s).position - p;
    return dot(d, d);
  };
  double lo = begin_s_ + (static_cast<double>(nearest) - 1.0) * table_step_m_, hi = lo + 2.0 * table_step_m_;
  if (nearest == 0) lo = begin_s_ - 1e6;             // before the road: straight on (at() extends it)
  if (nearest + 1 == table_.size()) hi = end_s_ + 1e6;
  constexpr double inv_phi = 0.6180339887498949;
  for (int i = 0; i < 200 && hi - lo > 1e-12 * std::max(1.0, std::abs(lo)); ++i) {
    const double c = hi - inv_phi * (hi - lo), d = lo + inv_phi * (hi - lo);
    if (d2(c) < d2(d)) hi = d;
    else lo = c;
  }
  // Then Newton on the tangential component, which golden section leaves at ~1e-8 of the step.
  double s = 0.5 * (lo + hi);
  for (int i = 0; i < 3; ++i) {
    const RoadPoint r = at(s);
    const double d = dot(p - r.position, r.normal());
    s += dot(p - r.position, r.tangent()) / std::max(0.1, 1.0 - r.curvature * d);
  }
  const RoadPoint r = at(s);
  return {s, dot(p - r.position, r.normal())};
}

Vec2 Road::to_cartesian(double s, double d) const {
  const RoadPoint r = at(s);
  return r.position + d * r.normal();
}

CartesianJet Road::map(const FrenetJet& jet) const {
  const double* s = jet.s;
  const double* d = jet.d;
  const RoadPoint r = at(s[0]);
  const double kr = r.curvature, kr1 = r.curvature_rate;
  // P = R(s) + d N(s): P' = A T + B N (docs/model.md §13), and their u-derivatives.
  const double q = 1.0 - kr * d[0], q1 = -(kr1 * s[1] * d[0] + kr * d[1]);
  const double q2 = -(kr1 * s[2] * d[0] + 2.0 * kr1 * s[1] * d[1] + kr * d[2]);
  const double a = s[1] * q, a1 = s[2] * q + s[1] * q1, a2 = s[3] * q + 2.0 * s[2] * q1 + s[1] * q2;
  const double b = d[1], b1 = d[2], b2 = d[3];
  const double sq = a * a + b * b, speed = std::sqrt(sq), sq1 = 2.0 * (a * a1 + b * b1);
  const double num = kr * s[1] * sq + a * b1 - b * a1;
  const double num1 = kr1 * s[1] * s[1] * sq + kr * s[2] * sq + kr * s[1] * sq1 + a * b2 - b * a2;
  CartesianJet c;
  c.position = r.position + d[0] * r.normal();
  c.speed = speed;
  c.relative_heading_rad = std::atan2(b, a);
  c.heading_rad = r.heading_rad + c.relative_heading_rad;
  const double den = speed + a;
  c.half_tan = den > 0.0 ? std::abs(b) / den : (b == 0.0 && a == 0.0 ? 0.0 : 1e300);
  c.curvature = num / (sq * speed);
  c.curvature_rate = (num1 / (sq * speed) - 1.5 * num * sq1 / (sq * sq * speed)) / speed;
  return c;
}

std::vector<Vec2> Road::polyline(double spacing_m) const {
  require_greater("spacing_m", spacing_m, 0.0);
  std::vector<Vec2> out;
  const int n = std::max(1, static_cast<int>(std::ceil((end_s_ - begin_s_) / spacing_m)));
  for (int i = 0; i <= n; ++i) out.push_back(at(begin_s_ + (end_s_ - begin_s_) * i / n).position);
  return out;
}

}  // namespace riskpath
