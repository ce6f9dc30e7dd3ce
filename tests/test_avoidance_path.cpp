// The double-quintic avoidance path: Formula 13 relations, end and junction properties, symmetry,
// and the published curves' reference figures (docs/model.md §7).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "riskpath/geometry/avoidance_path.hpp"

namespace riskpath {
namespace {

constexpr double deg = 180.0 / std::numbers::pi;
const AvoidanceParams scenario1_published{0.967, 4.281, 4.055, 8.420, 5.227};
const AvoidanceParams scenario2_published{0.5968, 4.280, 2.5176, 7.5544, 4.1640};

TEST(AvoidancePathTest, ControlPointsFollowFormula13) {
  const AvoidancePath path({0.0, 10.0}, scenario1_published);
  const auto p = path.control_points();
  // docs/model.md §7, with P5 = (10, 5.227) (the paper prints (5, 5.227)).
  const double expected[11][2] = {{0, 0},         {0.967, 0},     {4.281, 0},     {4.055, 5.227},
                                  {8.420, 5.227}, {10, 5.227},    {11.580, 5.227}, {15.945, 5.227},
                                  {15.719, 0},    {19.033, 0},    {20, 0}};
  for (int i = 0; i < 11; ++i) {
    EXPECT_NEAR(p[i].x, expected[i][0], 1e-12) << "P" << i;
    EXPECT_NEAR(p[i].y, expected[i][1], 1e-12) << "P" << i;
  }
}

TEST(AvoidancePathTest, PublishedCurvesMatchReferenceFigures) {
  struct Case {
    double x_risk;
    Vec2 risk;
    AvoidanceParams params;
    double length, k, heading_deg, min_distance;
  };
  for (const Case& c : {Case{10, {10, 0}, scenario1_published, 23.3322, 0.29291, 44.834, 5.2270},
                        Case{8, {8, -6}, scenario2_published, 18.5985, 0.29518, 44.967, 8.8888}}) {
    const AvoidancePath path({0.0, c.x_risk}, c.params);
    EXPECT_NEAR(path.length(), c.length, 1e-4);
    EXPECT_NEAR(path.max_abs_curvature().value, c.k, 1e-5);
    EXPECT_NEAR(path.max_abs_heading().value * deg, c.heading_deg, 1e-3);
    EXPECT_NEAR(path.min_distance_to(c.risk).value, c.min_distance, 1e-4);
  }
}

class RandomPaths : public ::testing::Test {
 protected:
  std::vector<AvoidancePath> paths;
  void SetUp() override {
    std::mt19937_64 rng(42);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (int i = 0; i < 200; ++i) {
      const double x5 = 3.0 + 20.0 * unit(rng);
      paths.emplace_back(PathAnchor{0.0, x5, {}},
                         AvoidanceParams{x5 * unit(rng), x5 * unit(rng), x5 * unit(rng), x5 * unit(rng), 16 * unit(rng) - 8});
    }
  }
};

TEST_F(RandomPaths, ZeroCurvatureAndHeadingAtP0P5P10) {
  for (const AvoidancePath& path : paths) {
    for (const BezierCurve* q : {&path.first(), &path.second()}) {
      for (double u : {0.0, 1.0}) {
        EXPECT_NEAR(q->curvature(u), 0.0, 1e-12);
        EXPECT_NEAR(std::sin(q->heading(u)), 0.0, 1e-12);
      }
    }
    EXPECT_NEAR(path.first().heading(0.0), 0.0, 1e-12);  // leaves along the global path
  }
}

TEST_F(RandomPaths, ContinuousAcrossP5) {
  for (const AvoidancePath& path : paths) {
    const Vec2 a = path.first().point(1.0), b = path.second().point(0.0);
    EXPECT_EQ(a.x, b.x);
    EXPECT_EQ(a.y, b.y);
    EXPECT_NEAR(path.first().heading(1.0), path.second().heading(0.0), 1e-12);
    EXPECT_NEAR(path.first().curvature(1.0), path.second().curvature(0.0), 1e-12);
  }
}

TEST_F(RandomPaths, SecondQuinticMirrorsTheFirst) {
  for (const AvoidancePath& path : paths) {
    const double x5 = path.anchor().x_mirror;
    for (double u : {0.0, 0.13, 0.5, 0.71, 0.999}) {
      const Vec2 a = path.first().point(1.0 - u), b = path.second().point(u);
      EXPECT_NEAR(b.x, 2 * x5 - a.x, 1e-11);
      EXPECT_NEAR(b.y, a.y, 1e-11);
      EXPECT_NEAR(path.second().curvature(u), path.first().curvature(1.0 - u), 1e-9 * (1 + std::abs(path.first().curvature(1.0 - u))));
      EXPECT_NEAR(std::abs(path.second().heading(u)), std::abs(path.first().heading(1.0 - u)), 1e-11);
    }
    EXPECT_NEAR(path.second().arc_length(), path.first().arc_length(), 1e-9);
    EXPECT_NEAR(path.second().max_abs_curvature().value, path.max_abs_curvature().value,
                1e-9 * (1 + path.max_abs_curvature().value));
  }
}

TEST(AvoidancePathTest, AStartStateFixesPositionHeadingAndCurvatureAtP0) {
  // Seeded random states and curves: Q1 starts at (0, offset) with the state's heading and
  // curvature (to 1e-9), Q2 is the one the curve would have from the global path, and the path
  // still meets it at P5 and rejoins with heading and curvature 0.
  std::mt19937_64 rng(1215);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int i = 0; i < 500; ++i) {
    const double x5 = 3.0 + 20.0 * unit(rng);
    double x[4] = {x5 * unit(rng), x5 * unit(rng), x5 * unit(rng), x5 * unit(rng)};
    std::sort(x, x + 2), std::sort(x + 2, x + 4);
    const AvoidanceParams p{x[0], x[1], x[2], x[3], 16 * unit(rng) - 8};
    const StartState state{4 * unit(rng) - 2, 1.4 * unit(rng) - 0.7, 0.6 * unit(rng) - 0.3};
    const AvoidancePath path(PathAnchor{0.0, x5, state}, p), plain(PathAnchor{0.0, x5, {}}, p);
    EXPECT_FALSE(path.mirror_symmetric());
    const Vec2 p0 = path.first().point(0.0);
    EXPECT_NEAR(p0.x, 0.0, 1e-12);
    EXPECT_NEAR(p0.y, state.offset_m, 1e-12);
    EXPECT_NEAR(path.first().heading(0.0), state.heading_rad, 1e-9) << i;
    EXPECT_NEAR(path.first().curvature(0.0), state.curvature, 1e-9 * (1 + std::abs(state.curvature))) << i;
    for (std::size_t k = 3; k < 11; ++k) {  // P3..P10 as from the global path
      EXPECT_EQ(path.control_points()[k].x, plain.control_points()[k].x);
      EXPECT_EQ(path.control_points()[k].y, plain.control_points()[k].y);
    }
    EXPECT_NEAR(path.first().heading(1.0), 0.0, 1e-12);
    EXPECT_NEAR(path.first().curvature(1.0), 0.0, 1e-12);
    EXPECT_NEAR(path.length(), path.first().arc_length() + path.second().arc_length(), 1e-12 * path.length());
  }
}

TEST(AvoidancePathTest, OnTheGlobalPathTheStartOrdinatesAreZero) {
  const std::array<double, 3> y = start_ordinates({0.0, 10.0, {}}, {1, 4, 4, 8, 5});
  for (const double v : y) EXPECT_EQ(v, 0.0);
  EXPECT_TRUE(AvoidancePath({0.0, 10.0, {}}, {1, 4, 4, 8, 5}).mirror_symmetric());
}

TEST(AvoidancePathTest, SamplesRunFromP0ToP10AtTheSpacing) {
  const AvoidancePath path({0.0, 10.0}, scenario1_published);
  const auto samples = path.sample(0.5);
  ASSERT_GE(samples.size(), 40u);
  EXPECT_EQ(samples.front().s, 0.0);
  EXPECT_NEAR(samples.front().position.x, 0.0, 1e-15);
  EXPECT_NEAR(samples.back().position.x, 20.0, 1e-12);
  EXPECT_NEAR(samples.back().position.y, 0.0, 1e-12);
  EXPECT_NEAR(samples.back().s, path.length(), 1e-9);
  for (std::size_t i = 0; i + 1 < samples.size(); ++i) {
    const double ds = samples[i + 1].s - samples[i].s;
    EXPECT_GT(ds, 0.0);
    EXPECT_LE(ds, 0.5 + 1e-9);
    // Chord length never exceeds arc length.
    EXPECT_LE(distance(samples[i].position, samples[i + 1].position), ds + 1e-9);
  }
  // Away from the junction and the end, samples are exactly 0.5 m apart along the path.
  EXPECT_NEAR(samples[5].s - samples[4].s, 0.5, 1e-12);
  EXPECT_NEAR(samples[samples.size() - 5].s - samples[samples.size() - 6].s, 0.5, 1e-9);
}

}  // namespace
}  // namespace riskpath
