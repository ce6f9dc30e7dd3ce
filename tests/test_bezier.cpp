// Bezier curves: evaluation, derivatives, curvature, arc length, extrema, sampling.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "riskpath/geometry/bezier.hpp"
#include "riskpath/error.hpp"

namespace riskpath {
namespace {

std::vector<Vec2> random_points(std::mt19937_64& rng, int degree) {
  std::uniform_real_distribution<double> coord(-10.0, 10.0);
  std::vector<Vec2> p;
  for (int i = 0; i <= degree; ++i) p.push_back({coord(rng), coord(rng)});
  return p;
}

// Brute force: the largest |f| over n + 1 evenly spaced samples, then golden-section refinement
// around the best sample. Independent of the library's root-based search.
template <class F>
double brute_max(const F& f, int n = 20000) {
  int best = 0;
  for (int i = 1; i <= n; ++i)
    if (f(static_cast<double>(i) / n) > f(static_cast<double>(best) / n)) best = i;
  double a = std::max(0.0, (best - 1.0) / n), b = std::min(1.0, (best + 1.0) / n);
  const double r = (std::sqrt(5.0) - 1.0) / 2.0;
  for (int it = 0; it < 100; ++it) {
    const double c = b - r * (b - a), d = a + r * (b - a);
    if (f(c) > f(d)) b = d;
    else a = c;
  }
  return std::max({f(0.5 * (a + b)), f(0.0), f(1.0)});
}

TEST(BezierTest, EvaluationEqualsDeCasteljau) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int degree = 1; degree <= 9; ++degree) {
    for (int trial = 0; trial < 20; ++trial) {
      const auto points = random_points(rng, degree);
      const BezierCurve curve(points);
      for (double u : {0.0, 1.0, 0.5, unit(rng), unit(rng), unit(rng)}) {
        const Vec2 a = curve.point(u), b = de_casteljau(points, u);
        EXPECT_NEAR(a.x, b.x, 1e-11) << "degree " << degree << " u " << u;
        EXPECT_NEAR(a.y, b.y, 1e-11) << "degree " << degree << " u " << u;
      }
    }
  }
}

TEST(BezierTest, EndpointsAndEndDerivatives) {
  const std::vector<Vec2> p = {{0, 0}, {1, 2}, {3, 3}, {4, 0}};
  const BezierCurve c(p);
  EXPECT_DOUBLE_EQ(c.point(0).x, 0.0);
  EXPECT_DOUBLE_EQ(c.point(1).x, 4.0);
  // B'(0) = n (P1 - P0), B'(1) = n (P3 - P2).
  EXPECT_NEAR(c.derivative(0).x, 3.0, 1e-14);
  EXPECT_NEAR(c.derivative(0).y, 6.0, 1e-14);
  EXPECT_NEAR(c.derivative(1).x, 3.0, 1e-14);
  EXPECT_NEAR(c.derivative(1).y, -9.0, 1e-14);
}

TEST(BezierTest, DerivativesMatchFiniteDifferences) {
  std::mt19937_64 rng(11);
  for (int degree = 2; degree <= 7; ++degree) {
    const BezierCurve c(random_points(rng, degree));
    for (double u : {0.1, 0.37, 0.5, 0.81}) {
      const double h = 1e-5;
      const Vec2 fd1 = (1.0 / (2 * h)) * (c.point(u + h) - c.point(u - h));
      const Vec2 fd2 = (1.0 / (2 * h)) * (c.derivative(u + h) - c.derivative(u - h));
      EXPECT_NEAR(c.derivative(u).x, fd1.x, 1e-6 * (1 + std::abs(fd1.x)));
      EXPECT_NEAR(c.derivative(u).y, fd1.y, 1e-6 * (1 + std::abs(fd1.y)));
      EXPECT_NEAR(c.second_derivative(u).x, fd2.x, 1e-5 * (1 + std::abs(fd2.x)));
      EXPECT_NEAR(c.second_derivative(u).y, fd2.y, 1e-5 * (1 + std::abs(fd2.y)));
    }
  }
}

// The quadratic with P0 (-1, 1), P1 (0, -1), P2 (1, 1) is the parabola y = x^2, x = 2u - 1.
const BezierCurve parabola({{-1, 1}, {0, -1}, {1, 1}});

TEST(BezierTest, ParabolaCurvatureHeadingAndLength) {
  for (double u : {0.0, 0.2, 0.5, 0.9, 1.0}) {
    const double x = 2 * u - 1;
    EXPECT_NEAR(parabola.curvature(u), 2.0 / std::pow(1 + 4 * x * x, 1.5), 1e-13);
    EXPECT_NEAR(parabola.heading(u), std::atan(2 * x), 1e-13);
  }
  EXPECT_NEAR(parabola.arc_length(), std::sqrt(5.0) + std::asinh(2.0) / 2.0, 1e-12);
  const CurveExtremum k = parabola.max_abs_curvature();
  EXPECT_NEAR(k.u, 0.5, 1e-10);
  EXPECT_NEAR(k.value, 2.0, 1e-12);
  EXPECT_NEAR(parabola.max_abs_heading().value, std::atan(2.0), 1e-13);
  // Closest point of y = x^2 to (0, 1): x^2 = 1/2, distance sqrt(3)/2; to (0, 2) the closest
  // point x^2 = 3/2 lies beyond the curve's end (1, 1), which is then the closest.
  EXPECT_NEAR(parabola.min_distance_to({0, 1}).value, std::sqrt(3.0) / 2.0, 1e-12);
  EXPECT_NEAR(parabola.min_distance_to({0, 2}).value, std::sqrt(2.0), 1e-12);
}

TEST(BezierTest, CurvatureSignFollowsTurnDirection) {
  const BezierCurve left({{0, 0}, {1, 0}, {2, 1}});
  const BezierCurve right({{0, 0}, {1, 0}, {2, -1}});
  EXPECT_GT(left.curvature(0.5), 0.0);
  EXPECT_LT(right.curvature(0.5), 0.0);
}

TEST(BezierTest, StraightLineWithUnevenControlPoints) {
  const BezierCurve line({{0, 0}, {0.5, 0}, {3, 0}, {3.5, 0}, {4, 0}, {10, 0}});
  EXPECT_NEAR(line.arc_length(), 10.0, 1e-12);
  EXPECT_EQ(line.max_abs_curvature().value, 0.0);
  EXPECT_EQ(line.max_abs_heading().value, 0.0);
}

TEST(BezierTest, ExtremaAgreeWithBruteForceOnRandomCurves) {
  std::mt19937_64 rng(2025);
  for (int trial = 0; trial < 40; ++trial) {
    const int degree = 3 + trial % 5;
    const BezierCurve c(random_points(rng, degree));
    const double k = c.max_abs_curvature().value;
    const double k_ref = brute_max([&](double u) { return std::abs(c.curvature(u)); });
    // The root-based search must find at least what any sampling finds, and not invent more.
    EXPECT_GE(k, k_ref * (1 - 1e-9)) << "trial " << trial;
    EXPECT_LE(k, k_ref * (1 + 1e-6)) << "trial " << trial;
    const double h = c.max_abs_heading().value;
    EXPECT_NEAR(h, brute_max([&](double u) { return std::abs(c.heading(u)); }), 1e-6 * h) << "trial " << trial;
    const Vec2 p{1.5, -2.0};
    const double d = c.min_distance_to(p).value;
    EXPECT_NEAR(d, -brute_max([&](double u) { return -distance(c.point(u), p); }), 1e-9 + 1e-7 * d) << "trial " << trial;
  }
}

TEST(BezierTest, SteerChangeIsTheArcLengthDerivativeOfTheWheelAngle) {
  // d delta / ds with delta = atan(L k), by central differences of the curvature over the arc.
  std::mt19937_64 rng(20261218);
  constexpr double wheelbase = 2.5;
  for (int trial = 0; trial < 20; ++trial) {
    const BezierCurve c(random_points(rng, 5));
    for (const double u : {0.13, 0.5, 0.77}) {
      constexpr double du = 1e-5;
      const double delta_ds = (std::atan(wheelbase * c.curvature(u + du)) - std::atan(wheelbase * c.curvature(u - du))) /
                              c.arc_length(u - du, u + du);
      EXPECT_NEAR(c.steer_change(u, wheelbase), delta_ds, 1e-5 * (1.0 + std::abs(delta_ds))) << "trial " << trial << " u " << u;
    }
  }
}

TEST(BezierTest, LargestSteerChangeAgreesWithBruteForce) {
  std::mt19937_64 rng(2026);
  for (int trial = 0; trial < 40; ++trial) {
    const BezierCurve c(random_points(rng, 3 + trial % 5));
    const double wheelbase = 1.0 + trial % 4;
    const double found = c.max_abs_steer_change(wheelbase).value;
    const double reference = brute_max([&](double u) { return std::abs(c.steer_change(u, wheelbase)); }, 200000);
    EXPECT_GE(found, reference * (1 - 1e-7)) << "trial " << trial;
    EXPECT_LE(found, reference * (1 + 1e-7)) << "trial " << trial;
  }
}

TEST(BezierTest, NarrowCurvatureSpikeAtAVanishingLegIsFound) {
  // A quintic shaped like the avoidance curve whose last leg P4 -> P5 nearly vanishes: the curve
  // turns in a sliver of u next to 1 (docs/model.md §2.4). 200 even samples do not see the spike.
  const BezierCurve c({{0, 0}, {0.2, 0}, {1.5, 0}, {1.7, 0.57}, {8.0 - 1e-4, 0.57}, {8.0, 0.57}});
  double sampled = 0.0;
  for (int i = 0; i <= 200; ++i) sampled = std::max(sampled, std::abs(c.curvature(i / 200.0)));
  const CurveExtremum k = c.max_abs_curvature();
  EXPECT_GT(k.u, 0.99);
  EXPECT_GT(k.value, 10.0 * sampled);
  // It is a true local maximum: its neighbours in u are lower.
  EXPECT_GE(k.value, std::abs(c.curvature(k.u * (1 - 1e-9))));
  EXPECT_GE(k.value, std::abs(c.curvature(std::min(1.0, k.u * (1 + 1e-9)))));
  // And no finer sampling of the end finds more.
  double fine = 0.0;
  for (int i = 0; i <= 200000; ++i) fine = std::max(fine, std::abs(c.curvature(0.99 + 0.01 * i / 200000.0)));
  EXPECT_GE(k.value, fine * (1 - 1e-9));
}

// The largest |k| within +-half of u0: 200001 samples, then golden-section refinement.
double local_max_abs_curvature(const BezierCurve& c, double u0, double half) {
  const double a0 = std::max(0.0, u0 - half), b0 = std::min(1.0, u0 + half);
  const int n = 200000;
  const auto f = [&](double u) { return std::abs(c.curvature(u)); };
  int best = 0;
  for (int i = 1; i <= n; ++i)
    if (f(a0 + (b0 - a0) * i / n) > f(a0 + (b0 - a0) * best / n)) best = i;
  double a = a0 + (b0 - a0) * std::max(0, best - 1) / n, b = a0 + (b0 - a0) * std::min(n, best + 1) / n;
  const double r = (std::sqrt(5.0) - 1.0) / 2.0;
  for (int it = 0; it < 100; ++it) {
    const double p = b - r * (b - a), q = a + r * (b - a);
    if (f(p) > f(q)) b = q;
    else a = p;
  }
  return std::max(f(0.5 * (a + b)), f(a0 + (b0 - a0) * best / n));
}

TEST(BezierTest, CurvatureSpikeWhereTheCurveNearlyStopsIsFound) {
  // riskpath_sweep --seed 1 --start 3772: a near-straight avoidance quintic whose backwards
  // P2 -> P3 leg makes x' dip to ~1e-9 near u = 0.5467; the global dk/du coefficients missed
  // the spike (1.3e-7 reported, 0.0263 true).
  const double h = 2.8951321439356086e-26;
  const BezierCurve sweep({{0, 0}, {9.94636558961721, 0}, {18.38471317141894, 0}, {8.967925752442827, h},
                           {9.316610817013478, h}, {23.062242096769744, h}});
  const CurveExtremum k = sweep.max_abs_curvature();
  const double reference = local_max_abs_curvature(sweep, 0.54669, 1e-4);
  EXPECT_GT(reference, 0.02);
  EXPECT_GE(k.value, reference * (1 - 1e-9));
  EXPECT_LE(k.value, reference * (1 + 1e-6));

  // Seeded random quintics made to nearly stop: x(u) += c u shifts x' so that its smallest value
  // becomes `dip`, from 1e-3 down to 1e-9 m/u (the curve spans ~20 m).
  std::mt19937_64 rng(77);
  int tested = 0;
  for (int trial = 0; trial < 80; ++trial) {
    std::vector<Vec2> p = random_points(rng, 5);
    const BezierCurve raw(p);
    double u_min = 0.0, x1_min = raw.derivative(0.0).x;
    for (int i = 1; i <= 100000; ++i)
      if (raw.derivative(i / 100000.0).x < x1_min) u_min = i / 100000.0, x1_min = raw.derivative(u_min).x;
    if (u_min < 0.05 || u_min > 0.95) continue;  // an interior dip only
    const double dip = std::pow(10.0, -3.0 - trial % 7);
    for (int i = 0; i <= 5; ++i) p[i].x += (dip - x1_min) * i / 5.0;
    // and y' small there too, so that the speed nearly vanishes: y(u) -= y'(u_min) u
    const double y1 = raw.derivative(u_min).y;
    for (int i = 0; i <= 5; ++i) p[i].y -= y1 * i / 5.0;
    const BezierCurve c(p);
    const double ref = local_max_abs_curvature(c, u_min, 2e-3);
    const CurveExtremum found = c.max_abs_curvature();
    ++tested;
    // |k| is known there only to the rounding of B' (~1e-16 max|B'|) relative to the dip.
    double max_d1 = 0.0;
    for (double u = 0.0; u <= 1.0; u += 1e-3) max_d1 = std::max(max_d1, norm(c.derivative(u)));
    const double tolerance = 1e-9 + 1e-14 * max_d1 / dip;
    EXPECT_GE(found.value, ref * (1 - tolerance)) << "trial " << trial << " dip " << dip;
    EXPECT_GE(found.value, brute_max([&](double u) { return std::abs(c.curvature(u)); }) * (1 - tolerance));
    // A value the curve takes (where the spike is sharper than sampling resolves, above it).
    EXPECT_EQ(found.value, std::abs(c.curvature(found.u))) << "trial " << trial;
  }
  EXPECT_GE(tested, 20);
}

TEST(BezierTest, ShapeDoesNotDependOnTheUnitOfLength) {
  // Curvature scales as 1 / length, heading not at all, down to curves 1e-303 m long (fuzz_evaluate
  // found one whose derivative products underflowed) and up to 1e300 m.
  std::mt19937_64 rng(5);
  for (int trial = 0; trial < 10; ++trial) {
    const std::vector<Vec2> p = random_points(rng, 5);
    const BezierCurve unit(p);
    const CurveExtremum k = unit.max_abs_curvature(), h = unit.max_abs_heading();
    for (double scale : {1e-303, 1e-150, 1e150, 1e300}) {
      std::vector<Vec2> q = p;
      for (Vec2& v : q) v = scale * v;
      const BezierCurve c(q);
      EXPECT_NEAR(c.max_abs_curvature().value * scale, k.value, 1e-9 * k.value) << trial << " " << scale;
      EXPECT_NEAR(c.max_abs_heading().value, h.value, 1e-12) << trial << " " << scale;
      EXPECT_NEAR(c.curvature(0.3) * scale, unit.curvature(0.3), 1e-12 * std::abs(unit.curvature(0.3)));
      EXPECT_NEAR(c.heading(0.3), unit.heading(0.3), 1e-15);
      EXPECT_NEAR(c.arc_length() / scale, unit.arc_length(), 1e-12 * unit.arc_length());
    }
  }
}

TEST(BezierTest, SamplingByArcLengthKeepsTheSpacing) {
  const BezierCurve c({{0, 0}, {1, 3}, {4, -2}, {6, 1}});
  const double total = c.arc_length();
  const auto samples = c.sample_by_arc_length(0.25);
  ASSERT_GE(samples.size(), 2u);
  EXPECT_EQ(samples.front().u, 0.0);
  EXPECT_DOUBLE_EQ(samples.back().s, total);
  EXPECT_EQ(samples.back().u, 1.0);
  for (std::size_t i = 0; i + 1 < samples.size(); ++i) {
    EXPECT_NEAR(c.arc_length(0.0, samples[i].u), samples[i].s, 1e-9);
    EXPECT_LT(samples[i].u, samples[i + 1].u);
    if (i + 2 < samples.size()) EXPECT_NEAR(samples[i + 1].s - samples[i].s, 0.25, 1e-12);
  }
  const auto offset = c.sample_by_arc_length(1.0, 0.4);
  EXPECT_NEAR(c.arc_length(0.0, offset.front().u), 0.4, 1e-9);
}

TEST(BezierTest, ParameterAtLengthInvertsArcLength) {
  const BezierCurve c({{0, 0}, {2, 5}, {5, 5}, {9, -1}, {10, 0}});
  for (double u : {0.0, 0.05, 0.3, 0.77, 1.0}) EXPECT_NEAR(c.parameter_at_length(c.arc_length(0.0, u)), u, 1e-10);
}

TEST(BezierTest, RejectsTooFewOrNonFinitePoints) {
  EXPECT_THROW(BezierCurve({{0, 0}}), Error);
  EXPECT_THROW(BezierCurve({{0, 0}, {NAN, 1}}), Error);
  EXPECT_THROW(BezierCurve({{0, 0}, {1, 1}}).sample_by_arc_length(0.0), Error);
}

}  // namespace
}  // namespace riskpath
