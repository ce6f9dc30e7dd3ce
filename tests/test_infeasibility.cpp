// The infeasibility argument (model/infeasibility.hpp, docs/model.md §11): the reach bound against
// an independent integral and against random curves, and the argument on problems whose answer
// is known.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "detail/random.hpp"
#include "riskpath/geometry/avoidance_path.hpp"
#include "riskpath/model/infeasibility.hpp"

namespace riskpath {
namespace {

constexpr double deg = std::numbers::pi / 180.0;

/// h = integral of tan(heading) over [0, x_risk] along the pointwise largest heading, sin(heading)
/// <= k_max min(x, x_risk - x) and heading <= the limit: composite Simpson, 20 000 intervals.
double reach_by_integral(double x_risk, double k_max, double max_heading_rad) {
  const auto tan_heading = [&](double x) {
    const double s = std::min(1.0, k_max * std::min(x, x_risk - x));
    return std::tan(std::min(std::asin(s), max_heading_rad));
  };
  constexpr int n = 20000;
  const double step = x_risk / n;
  double sum = tan_heading(0.0) + tan_heading(x_risk);
  for (int i = 1; i < n; ++i) sum += (i % 2 == 1 ? 4.0 : 2.0) * tan_heading(i * step);
  return sum * step / 3.0;
}

TEST(InfeasibilityTest, ReachIsTheIntegralOfTheLargestHeading) {
  // Arcs alone (x_risk / 2 <= R sin(limit)) and arcs joined by a straight at the limit.
  const struct { double x_risk, k_max, heading_deg; } cases[] = {
      {3.0, 0.3, 60.0}, {10.0, 0.3, 30.0}, {10.0, 0.05, 45.0}, {80.0, 0.1, 20.0}, {5.0, 0.39, 89.0}};
  for (const auto& c : cases) {
    const double expected = reach_by_integral(c.x_risk, c.k_max, c.heading_deg * deg);
    EXPECT_NEAR(reach_m(c.x_risk, c.k_max, c.heading_deg * deg), expected, 1e-6 * expected)
        << c.x_risk << " m, " << c.k_max << " 1/m, " << c.heading_deg << " deg";
  }
}

TEST(InfeasibilityTest, NoCurveGetsFartherAsideThanItsOwnLimitsAllow) {
  // Every avoidance curve, whatever its limits: |h| <= reach_m(x_risk, its largest |k|, its
  // largest |heading|), where that heading is below 90 deg (the bound's premise).
  detail::Random random(20261218);
  int checked = 0;
  for (int i = 0; i < 3000; ++i) {
    const double x5 = random.uniform(2.0, 80.0);
    double x[4];
    for (double& v : x) v = random.uniform(0.0, x5);
    std::sort(x, x + 4);
    const AvoidanceParams p{x[0], x[1], x[2], x[3], random.uniform(-0.8, 0.8) * x5};
    const AvoidancePath path({0.0, x5}, p);
    const double heading = path.max_abs_heading().value;
    if (!(heading < 89.0 * deg)) continue;
    const double k = path.max_abs_curvature().value;
    EXPECT_LE(std::abs(p.h), reach_m(x5, k, heading) * (1.0 + 1e-9) + 1e-12) << "curve " << i;
    ++checked;
  }
  EXPECT_GT(checked, 1000);
}

TEST(InfeasibilityTest, NoCurveTurnsParallelSoonerThanAnArcAtTheCurvatureLimit) {
  // Random curvature profiles, piecewise constant within +-k_max, from a start heading until the
  // heading first reaches 0 (below 90 deg throughout): the x they advance is never less than
  // turn_parallel_m; the arc at k_max advances exactly that.
  detail::Random random(20261224);
  int checked = 0;
  for (int i = 0; i < 2000; ++i) {
    const double k_max = random.uniform(0.01, 0.5), psi = random.uniform(1.0, 80.0) * deg;
    const double ds = 1e-3 / k_max;  // 1e-3 rad a step at most
    double heading = psi, x = 0.0, k = 0.0;
    bool reached = false;
    for (int step = 0; step < 2000000 && heading < 89.0 * deg; ++step) {
      if (step % 200 == 0) k = random.uniform(-0.3, 1.0) * k_max;  // mostly turning back
      const double next = heading - k * ds;
      if (next <= 0.0) {  // the rest of this step, to heading 0 exactly
        x += std::cos(heading) * heading / k;  // (heading / k <= ds; cos over it ~ cos(heading))
        reached = true;
        break;
      }
      x += 0.5 * (std::cos(heading) + std::cos(next)) * ds;
      heading = next;
    }
    if (!reached) continue;
    EXPECT_GE(x, turn_parallel_m(psi, k_max) * (1.0 - 1e-4)) << "profile " << i;
    ++checked;
  }
  EXPECT_GT(checked, 1000);
  // The arc at k_max meets the bound: the same integration at k = k_max throughout.
  const double k_max = 0.1, psi = 40.0 * deg, ds = 1e-4;
  double heading = psi, x = 0.0;
  while (heading - k_max * ds > 0.0) {
    x += 0.5 * (std::cos(heading) + std::cos(heading - k_max * ds)) * ds;
    heading -= k_max * ds;
  }
  x += std::cos(heading) * heading / k_max;
  EXPECT_NEAR(x, turn_parallel_m(psi, k_max), 1e-5 * x);
  EXPECT_NEAR(turn_parallel_m(30.0 * deg, 0.1), 5.0, 1e-12);      // R sin 30 deg, R = 10 m
  EXPECT_DOUBLE_EQ(turn_parallel_m(-30.0 * deg, 0.1), turn_parallel_m(30.0 * deg, 0.1));
}

PlanningProblem risk_ahead(double x_m, double y_m) {
  PlanningProblem p;
  p.risks = {{{x_m, y_m}, 1.0, 0.02}};
  return p;
}

TEST(InfeasibilityTest, ACorridorInsideTheCircleIsProven) {
  PlanningProblem p = risk_ahead(10.0, 0.0);  // R_V 2.7 m
  p.corridor = Corridor{0.5, 0.5};
  const auto argument = infeasibility_argument(p);
  ASSERT_TRUE(argument);
  EXPECT_NE(argument->find("every h the corridor allows, [-0.5, 0.5] m, is inside it"), std::string::npos) << *argument;
  p.corridor = Corridor{0.5, 2.8};  // room on the right, past 2.7 m
  EXPECT_FALSE(infeasibility_argument(p));
}

TEST(InfeasibilityTest, ARiskTooCloseToTurnAsideIsProvenByTheReach) {
  PlanningProblem p = risk_ahead(10.0, 0.0);
  p.vehicle.speed_mps = 15.0;  // k_max = 0.4 g / v^2 = 0.0174 1/m: |h| <= 0.44 m at 10 m
  const double reach = reach_m(10.0, max_curvature(p.vehicle), p.vehicle.max_heading_rad);
  ASSERT_LT(reach, p.vehicle.radius_m);
  const auto argument = infeasibility_argument(p);
  ASSERT_TRUE(argument);
  EXPECT_NE(argument->find("than arc-straight-arc"), std::string::npos) << *argument;
  p.vehicle.speed_mps = 4.0;  // the paper's vehicle: planned (test_planner.cpp)
  EXPECT_FALSE(infeasibility_argument(p));
}

// Issue #15: the suite's start-state-021 (38.2 deg, 11 m/s) has no path of the paper's family, whose
// Q1 is parallel to the global path at x_risk 7.13 m: turning parallel takes 20.3 m. Planned by the
// knot chain instead (test_cli.cpp).
TEST(InfeasibilityTest, AStartHeadingThatCannotTurnParallelByTheRiskIsProven) {
  PlanningProblem p = risk_ahead(7.126965, -5.427302);
  p.vehicle.speed_mps = 10.974173;
  p.vehicle.wheelbase_m = 3.088687;
  p.vehicle.max_lateral_accel_mps2 = 0.373494 * standard_gravity_mps2;
  p.vehicle.max_heading_rad = 51.98428 * deg;
  p.start_state.heading_rad = 38.200669 * deg;
  const auto argument = infeasibility_argument(p);
  ASSERT_TRUE(argument);
  EXPECT_NE(argument->find("turns parallel in less than sin|heading| / k_max = 20.3"), std::string::npos) << *argument;
  p.start_state.heading_rad = 5.0 * deg;  // 2.86 m: in time
  const auto in_time = infeasibility_argument(p);
  EXPECT_TRUE(!in_time || in_time->find("turns parallel") == std::string::npos) << *in_time;
}

// A start state past a limit every path holds at its start is a proof for both families; on a
// bend the curvature is not claimed (the road's own adds to it).
TEST(InfeasibilityTest, AStartPastTheHeadingOrCurvatureLimitIsProvenForEveryPath) {
  PlanningProblem p = risk_ahead(20.0, 0.0);  // 45 deg, k_max 0.4 g / 16 = 0.245 1/m
  p.start_state.heading_rad = 46.0 * deg;
  auto argument = start_state_argument(p);
  ASSERT_TRUE(argument);
  EXPECT_NE(argument->find("past the heading limit 45 deg"), std::string::npos) << *argument;
  EXPECT_EQ(infeasibility_argument(p), argument);
  p.start_state.heading_rad = -45.0 * deg;  // at the limit: no proof
  EXPECT_FALSE(start_state_argument(p));
  p.start_state.heading_rad = 0.0;
  p.start_state.curvature = -1.01 * max_curvature(p.vehicle);
  argument = start_state_argument(p);
  ASSERT_TRUE(argument);
  EXPECT_NE(argument->find("past k_max"), std::string::npos) << *argument;
  p.start_state.curvature = max_curvature(p.vehicle);
  EXPECT_FALSE(start_state_argument(p));
}

// Issue #16: a chain's "no feasible path" carries a proof where a keep-out circle covers the
// corridor's whole width at the risk's station, on a straight road and along a bend.
TEST(InfeasibilityTest, AKeepOutCircleAcrossTheCorridorIsAProof) {
  PlanningProblem p;
  p.risks = {{{12, 0.5}, 1.0, 0.1, 3.0}, {{30, -2}, 1.0, 0.1}};
  p.corridor = Corridor{1.5, 2.0};  // the farthest corner (12, -2) lies 2.5 m from the centre
  const std::optional<std::string> proof = corridor_blocked_argument(p);
  ASSERT_TRUE(proof.has_value());
  EXPECT_EQ(proof->rfind("proven: the keep-out circle of risks[0] (radius 3 m)", 0), 0u) << *proof;
  p.corridor = Corridor{1.5, 2.6};  // now (12, -2.6) lies 3.1 m away: a path can pass there
  EXPECT_FALSE(corridor_blocked_argument(p).has_value());
  p.corridor.reset();
  EXPECT_FALSE(corridor_blocked_argument(p).has_value());
  // Along a road bending left (radius 40 m): the cross-section at the risk's station.
  std::vector<Vec2> arc;
  for (int i = 0; i <= 60; ++i) arc.push_back({40 * std::sin(i / 40.0), 40 * (1 - std::cos(i / 40.0))});
  p.road.emplace(arc, Vec2{0, 0});
  p.risks = {{p.road->to_cartesian(20, 0.0), 1.0, 0.1, 3.0}, {p.road->to_cartesian(40, 0.0), 1.0, 0.1}};
  p.corridor = Corridor{2.0, 2.0};
  ASSERT_TRUE(corridor_blocked_argument(p).has_value());
  p.corridor = Corridor{2.0, 3.5};
  EXPECT_FALSE(corridor_blocked_argument(p).has_value());
}

}  // namespace
}  // namespace riskpath
