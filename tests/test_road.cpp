// A global path that bends (src/geometry/road.cpp): the smoothed road and its Frenet frame,
// checked against a straight line, a circle, and finite differences of the plane curve.

#include "riskpath/geometry/road.hpp"

#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "riskpath/error.hpp"

namespace riskpath {
namespace {

/// Points every `step_m` along a circle of `radius_m`, centre (0, radius_m), from the origin
/// heading +X, over `angle_rad`.
std::vector<Vec2> arc(double radius_m, double angle_rad, double step_m) {
  std::vector<Vec2> p;
  const int n = static_cast<int>(std::ceil(radius_m * angle_rad / step_m));
  for (int i = 0; i <= n; ++i) {
    const double a = angle_rad * i / n;
    p.push_back({radius_m * std::sin(a), radius_m * (1.0 - std::cos(a))});
  }
  return p;
}

TEST(RoadTest, AStraightPolylineIsItsLine) {
  const Road road({{-10, 0}, {0, 0}, {30, 0}}, {5, 2});
  EXPECT_NEAR(road.begin_s(), -15.0, 1e-9);  // s = 0 where the origin projects
  EXPECT_NEAR(road.end_s(), 25.0, 1e-9);
  for (double s : {-12.0, 0.0, 7.3, 24.9}) {
    const RoadPoint p = road.at(s);
    EXPECT_NEAR(p.position.x, 5.0 + s, 1e-9) << s;
    EXPECT_NEAR(p.position.y, 0.0, 1e-9) << s;
    EXPECT_NEAR(p.curvature, 0.0, 1e-12) << s;
  }
  const Vec2 sd = road.project({12, -3});
  EXPECT_NEAR(sd.x, 7.0, 1e-9);
  EXPECT_NEAR(sd.y, -3.0, 1e-9);
}

TEST(RoadTest, ACircleHasItsCurvatureAndArcLength) {
  const double radius = 50.0, angle = 1.2;
  const Road road(arc(radius, angle, 2.0), {0, 0});
  EXPECT_NEAR(road.end_s(), radius * angle, 1e-3);  // the spline's length: the arc's within 1 mm
  for (double s = 10.0; s <= 50.0; s += 5.0) {       // away from the natural ends (curvature 0 there)
    const RoadPoint p = road.at(s);
    EXPECT_NEAR(p.curvature, 1.0 / radius, 1e-4) << s;
    EXPECT_NEAR(p.heading_rad, s / radius, 1e-4) << s;
    EXPECT_NEAR(distance(p.position, {0, radius}), radius, 1e-4) << s;
  }
  // Offsets are radial: inside the circle (d > 0, to the left) the distance to the centre shrinks.
  EXPECT_NEAR(distance(road.to_cartesian(30.0, 5.0), {0, radius}), radius - 5.0, 1e-4);
  const Vec2 sd = road.project({(radius + 3.0) * std::sin(0.5), radius - (radius + 3.0) * std::cos(0.5)});
  EXPECT_NEAR(sd.x, 0.5 * radius, 1e-4);
  EXPECT_NEAR(sd.y, -3.0, 1e-4);
}

/// The Frenet curve s = 5 + 20 u, d = 3 u^2 (1 - u) on the road, with its u-derivatives.
FrenetJet jet_at(double u) {
  FrenetJet j;
  j.s[0] = 5.0 + 20.0 * u, j.s[1] = 20.0;
  j.d[0] = 3.0 * u * u * (1 - u), j.d[1] = 6.0 * u - 9.0 * u * u, j.d[2] = 6.0 - 18.0 * u, j.d[3] = -18.0;
  return j;
}

TEST(RoadTest, TheFrenetMapAgreesWithFiniteDifferencesOfThePlaneCurve) {
  const Road road(arc(40.0, 1.0, 1.0), {0, 0});
  const double h = 1e-4;
  for (double u = 0.1; u < 0.95; u += 0.1) {
    const CartesianJet c = road.map(jet_at(u));
    const Vec2 p0 = road.map(jet_at(u - h)).position, p1 = c.position, p2 = road.map(jet_at(u + h)).position;
    const Vec2 v = (0.5 / h) * (p2 - p0), a = (1.0 / (h * h)) * (p2 - 2.0 * p1 + p0);
    EXPECT_NEAR(c.speed, norm(v), 1e-5 * norm(v)) << u;
    EXPECT_NEAR(c.curvature, cross(v, a) / std::pow(norm(v), 3), 1e-4) << u;
    EXPECT_NEAR(c.heading_rad, std::atan2(v.y, v.x), 1e-6) << u;
    EXPECT_NEAR(c.relative_heading_rad, c.heading_rad - road.at(jet_at(u).s[0]).heading_rad, 1e-12) << u;
    // The curvature's rate per metre of the curve, against the change of the map's own curvature.
    const double k0 = road.map(jet_at(u - h)).curvature, k2 = road.map(jet_at(u + h)).curvature;
    EXPECT_NEAR(c.curvature_rate, (k2 - k0) / (2.0 * h) / c.speed, 1e-4) << u;
  }
}

TEST(RoadTest, ARebasedRoadIsTheSameRoadSeenFromOneOfItsPoints) {
  const Road road(arc(40.0, 1.5, 0.5), {0, 0});
  const double s0 = 17.3;
  const Road moved = road.rebased(s0);
  const RoadPoint o = road.at(s0);
  EXPECT_NEAR(norm(moved.at(0.0).position), 0.0, 1e-12);
  EXPECT_NEAR(moved.at(0.0).heading_rad, 0.0, 1e-12);
  EXPECT_NEAR(moved.end_s(), road.end_s() - s0, 1e-12);
  for (const double s : {-20.0, -3.0, 0.0, 4.2, 25.0, 80.0}) {
    const RoadPoint a = road.at(s0 + s), b = moved.at(s);
    const Vec2 d = a.position - o.position;
    EXPECT_NEAR(b.position.x, d.x * std::cos(o.heading_rad) + d.y * std::sin(o.heading_rad), 1e-9) << s;
    EXPECT_NEAR(b.position.y, -d.x * std::sin(o.heading_rad) + d.y * std::cos(o.heading_rad), 1e-9) << s;
    EXPECT_NEAR(b.heading_rad, a.heading_rad - o.heading_rad, 1e-12) << s;
    EXPECT_NEAR(b.curvature, a.curvature, 1e-12) << s;
    EXPECT_NEAR(moved.project(b.position).x, s, 1e-6) << s;
  }
}

TEST(RoadTest, BadPolylinesNameTheField) {
  EXPECT_THROW(Road({{0, 0}}, {0, 0}), Error);
  EXPECT_THROW(Road({{0, 0}, {0, 0}}, {0, 0}), Error);                 // points coincide
  EXPECT_THROW(Road({{0, 0}, {10, 0}, {0, 0.5}}, {0, 0}), Error);      // turns back
  EXPECT_THROW(Road({{0, 0}, {NAN, 0}}, {0, 0}), Error);
  try {
    Road({{0, 0}, {10, 0}, {10.0005, 0}}, {0, 0});
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("global_path[2]"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace riskpath
