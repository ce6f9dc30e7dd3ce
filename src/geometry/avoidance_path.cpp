#include "riskpath/geometry/avoidance_path.hpp"

#include <cmath>

#include <fmt/format.h>

#include "geometry/detail/segment_sampling.hpp"
#include "riskpath/error.hpp"

namespace riskpath {
namespace {

std::array<Vec2, 11> make_control_points(const PathAnchor& a, const AvoidanceParams& p) {
  const double x0 = a.x_start;
  const double x5 = a.x_mirror;
  const auto mirror = [x5](double x) { return 2.0 * x5 - x; };
  const std::array<double, 3> y = a.start.on_global_path() ? std::array<double, 3>{} : start_ordinates(a, p);
  return {{{x0, y[0]}, {p.x1, y[1]}, {p.x2, y[2]}, {p.x3, p.h}, {p.x4, p.h}, {x5, p.h},
           {mirror(p.x4), p.h}, {mirror(p.x3), p.h}, {mirror(p.x2), 0.0}, {mirror(p.x1), 0.0}, {mirror(x0), 0.0}}};
}

/// The larger of Q1's extreme and Q2's (at u + 1), or Q1's alone where Q2 mirrors it.
template <class F>
CurveExtremum larger_of(const AvoidancePath& path, const F& extreme) {
  const CurveExtremum a = extreme(path.first());
  if (path.mirror_symmetric()) return a;
  CurveExtremum b = extreme(path.second());
  b.u += 1.0;
  return b.value > a.value ? b : a;
}

std::vector<Vec2> slice(const std::array<Vec2, 11>& points, int first) {
  return {points.begin() + first, points.begin() + first + 6};
}

}  // namespace

std::array<double, 3> start_ordinates(const PathAnchor& a, const AvoidanceParams& p) {
  const StartState& s = a.start;
  const double dx = p.x1 - a.x_start, dy = dx * std::tan(s.heading_rad);
  if (!(dx > 0.0)) return {s.offset_m, s.offset_m, s.offset_m};  // P1 on P0 (out of order): no tangent
  const double y1 = s.offset_m + dy;
  const double leg3 = std::pow(std::hypot(dx, dy), 3);
  return {s.offset_m, y1, y1 + (1.25 * s.curvature * leg3 + dy * (p.x2 - p.x1)) / dx};
}

AvoidancePath::AvoidancePath(const PathAnchor& anchor, const AvoidanceParams& params)
    : anchor_(anchor),
      params_(params),
      first_(slice(make_control_points(anchor, params), 0)),
      second_(slice(make_control_points(anchor, params), 5)) {
  if (!(anchor.x_mirror > anchor.x_start))
    throw_field_error("PathAnchor.x_mirror", anchor.x_mirror, "must be > x_start");
}

std::array<Vec2, 11> AvoidancePath::control_points() const { return make_control_points(anchor_, params_); }

double AvoidancePath::length() const {
  return mirror_symmetric() ? 2.0 * first_.arc_length() : first_.arc_length() + second_.arc_length();
}

CurveExtremum AvoidancePath::max_abs_curvature() const {
  return larger_of(*this, [](const BezierCurve& q) { return q.max_abs_curvature(); });
}

CurveExtremum AvoidancePath::max_abs_heading() const {
  return larger_of(*this, [](const BezierCurve& q) { return q.max_abs_heading(); });
}

CurveExtremum AvoidancePath::max_abs_steer_change(double wheelbase_m) const {
  return larger_of(*this, [wheelbase_m](const BezierCurve& q) { return q.max_abs_steer_change(wheelbase_m); });
}

CurveExtremum AvoidancePath::min_distance_to(Vec2 p) const {
  const CurveExtremum a = first_.min_distance_to(p);
  CurveExtremum b = second_.min_distance_to(p);
  b.u += 1.0;
  return b.value < a.value ? b : a;
}

std::vector<PathSample> AvoidancePath::sample(double spacing) const {
  const double half = first_.arc_length();
  return detail::sample_segments({&first_, &second_}, {half, mirror_symmetric() ? half : second_.arc_length()}, spacing);
}

namespace detail {

std::vector<PathSample> sample_segments(const std::vector<const BezierCurve*>& segments,
                                        const std::vector<double>& lengths, double spacing) {
  require_greater("spacing", spacing, 0.0);
  // A bound on the output (issue #7): a long path at a fine spacing must not fill memory.
  constexpr double max_samples = 1e6;
  double total = 0.0;
  for (double l : lengths) total += l;
  if (!(total / spacing <= max_samples)) {
    throw Error(fmt::format("spacing = {} m: a {:.6g} m path would need more than {:.0f} waypoints; use a larger "
                            "spacing", spacing, total, max_samples));
  }
  std::vector<PathSample> out;
  double s0 = 0.0;  // arc length at the segment's start
  for (std::size_t i = 0; i < segments.size(); ++i) {
    const BezierCurve& curve = *segments[i];
    double next = 0.0;  // the segment's first sample, m from its start
    if (i > 0) {        // the join itself is the previous segment's last sample
      next = std::ceil(s0 / spacing) * spacing - s0;
      if (next <= 1e-9 * spacing) next += spacing;
    }
    for (const ArcSample& a : curve.sample_by_arc_length(spacing, next))
      out.push_back({s0 + a.s, curve.point(a.u), curve.heading(a.u), curve.curvature(a.u)});
    s0 += lengths[i];
  }
  return out;
}

}  // namespace detail

}  // namespace riskpath
