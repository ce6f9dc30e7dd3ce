#include "riskpath/geometry/knot_chain.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "geometry/detail/gauss_legendre.hpp"
#include "geometry/detail/segment_sampling.hpp"
#include "riskpath/error.hpp"

namespace riskpath {
namespace {

std::vector<BezierCurve> make_segments(const std::vector<Knot>& knots, const std::vector<SegmentShape>& shapes) {
  std::vector<BezierCurve> out;
  out.reserve(shapes.size());
  for (std::size_t i = 0; i < shapes.size(); ++i) out.emplace_back(segment_control_points(knots[i], knots[i + 1], shapes[i]));
  return out;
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

std::vector<Vec2> segment_control_points(const Knot& from, const Knot& to, const SegmentShape& shape) {
  const double span = to.x_m - from.x_m;
  const auto at = [&](double share) { return from.x_m + share * span; };
  return {{from.x_m, from.offset_m}, {at(shape.p1), from.offset_m}, {at(shape.p2), from.offset_m},
          {at(shape.p3), to.offset_m},  {at(shape.p4), to.offset_m},   {to.x_m, to.offset_m}};
}

KnotChain::KnotChain(std::vector<Knot> knots, std::vector<SegmentShape> shapes)
    : knots_(std::move(knots)), shapes_(std::move(shapes)) {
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
  segments_ = make_segments(knots_, shapes_);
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
