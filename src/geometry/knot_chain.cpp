#include "riskpath/geometry/knot_chain.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <tuple>
#include <utility>

#include <fmt/format.h>

#include "geometry/detail/gauss_legendre.hpp"
#include "geometry/detail/segment_sampling.hpp"
#include "riskpath/error.hpp"

namespace riskpath {
namespace {

std::vector<BezierCurve> make_segments(const std::vector<Knot>& knots, const std::vector<SegmentShape>& shapes,
                                       const ChainStart& start) {
  std::vector<BezierCurve> out;
  out.reserve(shapes.size());
  for (std::size_t i = 0; i < shapes.size(); ++i)
    out.emplace_back(segment_control_points(knots[i], knots[i + 1], shapes[i], i == 0 ? &start : nullptr));
  return out;
}

/// The ordinates of the first segment's P1 and P2 that give it the start's heading and curvature
/// at P0 = (x0, y0), P1 and P2 at abscissae x1 and x2 (docs/model.md §12). In a road's Frenet
/// frame (x = s, y = d) with Q = 1 - k_r d, the heading from the road is atan2(d', s' Q) and the
/// curvature in the plane (k_r s' |P'|^2 + A d'' - d' A') / |P'|^3 with A = s' Q and
/// A' = s'' Q - s' (k_r' s' d + k_r d') (§13), which is linear in d''; on a straight road (k_r = 0)
/// the plane's own formulas, as start_ordinates (avoidance_path.hpp). The curvature in the plane is
/// the start's plus the road's parallel's, k_r / Q.
std::pair<double, double> entry_ordinates(const ChainStart& c, double x0, double y0, double x1, double x2) {
  const double dx = x1 - x0;
  if (!(dx > 0.0)) return {y0, y0};  // P1 on P0 (out of order): no tangent
  const double q = 1.0 - c.road_curvature * y0, curvature = c.curvature + c.road_curvature / q;
  const double y1 = y0 + dx * q * std::tan(c.heading_rad);
  const double s1 = 5.0 * dx, d1 = 5.0 * (y1 - y0), s2 = 20.0 * (x2 - 2.0 * x1 + x0);
  const double a = s1 * q, a1 = s2 * q - s1 * (c.road_curvature_rate * s1 * y0 + c.road_curvature * d1);
  const double speed2 = a * a + d1 * d1;
  const double d2 = (curvature * speed2 * std::sqrt(speed2) - c.road_curvature * s1 * speed2 + d1 * a1) / a;
  return {y1, d2 / 20.0 + 2.0 * y1 - y0};
}

/// The extreme `better` prefers of `extreme` over the segments, u on [0, n].
template <class F, class Better>
CurveExtremum over_segments(const std::vector<BezierCurve>& segments, const F& extreme, const Better& better) {
  CurveExtremum best = extreme(segments.front());
  for (std::size_t i = 1; i < segments.size(); ++i) {
    CurveExtremum e = extreme(segments[i]);
    e.u += static_cast<double>(i);
    if (better(e.value, best.value)) best = e;
  }
  return best;
}

CurveExtremum largest(const std::vector<BezierCurve>& segments, const auto& extreme) {
  return over_segments(segments, extreme, [](double a, double b) { return a > b; });
}

}  // namespace

std::vector<Vec2> segment_control_points(const Knot& from, const Knot& to, const SegmentShape& shape,
                                         const ChainStart* start) {
  const double span = to.x_m - from.x_m;
  const auto at = [&](double share) { return from.x_m + share * span; };
  double y1 = from.offset_m, y2 = from.offset_m;
  if (start && !start->along_the_road()) std::tie(y1, y2) = entry_ordinates(*start, from.x_m, from.offset_m, at(shape.p1), at(shape.p2));
  return {{from.x_m, from.offset_m}, {at(shape.p1), y1}, {at(shape.p2), y2},
          {at(shape.p3), to.offset_m},  {at(shape.p4), to.offset_m},   {to.x_m, to.offset_m}};
}

KnotChain::KnotChain(std::vector<Knot> knots, std::vector<SegmentShape> shapes, ChainStart start)
    : knots_(std::move(knots)), shapes_(std::move(shapes)), start_(start) {
  if (knots_.size() < 2) throw Error(fmt::format("knots: {} given, a chain needs at least 2", knots_.size()));
  if (shapes_.size() + 1 != knots_.size())
    throw Error(fmt::format("shapes: {} given for {} knots; one per segment, {}", shapes_.size(), knots_.size(),
                            knots_.size() - 1));
  for (std::size_t i = 0; i < knots_.size(); ++i) {
    require_finite(fmt::format("knots[{}].x_m", i), knots_[i].x_m);
    require_finite(fmt::format("knots[{}].offset_m", i), knots_[i].offset_m);
    if (i > 0 && !(knots_[i].x_m > knots_[i - 1].x_m))
      throw_field_error(fmt::format("knots[{}].x_m", i), knots_[i].x_m, fmt::format("must be > knots[{}].x_m = {}", i - 1, knots_[i - 1].x_m));
  }
  if (!(std::abs(start_.heading_rad) < std::numbers::pi / 2))
    throw_field_error("start.heading_rad", start_.heading_rad, "must be within (-pi/2, pi/2)");
  require_finite("start.curvature", start_.curvature);
  require_finite("start.road_curvature", start_.road_curvature);
  require_finite("start.road_curvature_rate", start_.road_curvature_rate);
  segments_ = make_segments(knots_, shapes_, start_);
}

double KnotChain::length() const {
  double total = 0.0;
  for (const BezierCurve& q : segments_) total += q.arc_length();
  return total;
}

CurveExtremum KnotChain::max_abs_curvature() const {
  return largest(segments_, [](const BezierCurve& q) { return q.max_abs_curvature(); });
}

CurveExtremum KnotChain::max_abs_heading() const {
  return largest(segments_, [](const BezierCurve& q) { return q.max_abs_heading(); });
}

CurveExtremum KnotChain::max_abs_steer_change(double wheelbase_m) const {
  return largest(segments_, [wheelbase_m](const BezierCurve& q) { return q.max_abs_steer_change(wheelbase_m); });
}

CurveExtremum KnotChain::min_distance_to(Vec2 p) const {
  return over_segments(segments_, [p](const BezierCurve& q) { return q.min_distance_to(p); },
                       [](double a, double b) { return a < b; });
}

double KnotChain::max_abs_offset() const {
  double m = 0.0;
  for (const Knot& k : knots_) m = std::max(m, std::abs(k.offset_m));
  for (const Vec2& p : segments_.front().control_points()) m = std::max(m, std::abs(p.y));
  return m;
}

std::vector<PathSample> KnotChain::sample(double spacing) const {
  std::vector<const BezierCurve*> curves;
  std::vector<double> lengths;
  for (const BezierCurve& q : segments_) curves.push_back(&q), lengths.push_back(q.arc_length());
  return detail::sample_segments(curves, lengths, spacing);
}

namespace {

/// A segment's point on the road at u: the Frenet jet of the Bezier curve `q` (its hodograph
/// `h`), mapped.
CartesianJet on_road(const BezierCurve& q, const BezierCurve& h, const Road& road, double u) {
  const Vec2 p = q.point(u), d1 = h.point(u), d2 = h.derivative(u), d3 = h.second_derivative(u);
  FrenetJet jet;
  jet.s[0] = p.x, jet.s[1] = d1.x, jet.s[2] = d2.x, jet.s[3] = d3.x;
  jet.d[0] = p.y, jet.d[1] = d1.y, jet.d[2] = d2.y, jet.d[3] = d3.y;
  return road.map(jet);
}

}  // namespace

std::vector<PathSample> KnotChain::sample_on(const Road& road, double spacing) const {
  require_greater("spacing", spacing, 0.0);
  constexpr int intervals = 512;  // per segment: the arc length table, 3 Gauss-Legendre nodes each
  static const detail::GaussLegendreRule rule = detail::gauss_legendre(3);
  std::vector<PathSample> out;
  double s0 = 0.0, next = 0.0;  // the path's arc length at the segment's start; the next sample's
  for (std::size_t g = 0; g < segments_.size(); ++g) {
    const BezierCurve& q = segments_[g];
    const BezierCurve h = q.derivative_curve();
    std::vector<double> arc{0.0};
    for (int j = 0; j < intervals; ++j) {
      double sum = 0.0;
      for (std::size_t n = 0; n < rule.nodes.size(); ++n) sum += rule.weights[n] * on_road(q, h, road, (j + rule.nodes[n]) / intervals).speed;
      arc.push_back(arc.back() + sum / intervals);
    }
    if (!((s0 + arc.back()) / spacing <= 1e6))
      throw Error(fmt::format("spacing = {} m: the path would need more than 1e6 waypoints; use a larger spacing", spacing));
    const bool last = g + 1 == segments_.size();
    for (int j = 0; next <= s0 + arc.back() + (last ? 1e-9 * spacing : -1e-9 * spacing);) {
      const double target = next - s0;
      while (j + 1 < intervals && arc[j + 1] < target) ++j;
      const double share = std::clamp((target - arc[j]) / std::max(arc[j + 1] - arc[j], 1e-300), 0.0, 1.0);
      const double u = (j + share) / intervals;
      const CartesianJet c = on_road(q, h, road, u);
      const Vec2 station = q.point(u);
      out.push_back({next, c.position, c.relative_heading_rad, c.curvature,
                     RoadStation{station.x, station.y, c.heading_rad - c.relative_heading_rad}});
      next += spacing;
    }
    s0 += arc.back();
  }
  if (out.empty() || out.back().s < s0 - 1e-9 * spacing) {  // the end itself
    const BezierCurve& q = segments_.back();
    const CartesianJet c = on_road(q, q.derivative_curve(), road, 1.0);
    const Vec2 station = q.point(1.0);
    out.push_back({s0, c.position, c.relative_heading_rad, c.curvature, RoadStation{station.x, station.y, c.heading_rad - c.relative_heading_rad}});
  }
  return out;
}

}  // namespace riskpath
