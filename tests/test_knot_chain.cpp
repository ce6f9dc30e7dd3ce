// The knot chain (docs/model.md §12): knots passed parallel to the global path with zero curvature,
// the paper's Q1 as its two-knot case, exact extremes against dense sampling, and sampling.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <tuple>

#include "riskpath/error.hpp"
#include "riskpath/geometry/avoidance_path.hpp"
#include "riskpath/geometry/knot_chain.hpp"
#include "riskpath/geometry/road.hpp"

namespace riskpath {
namespace {

/// A chain past two risks on opposite sides, 15 m apart, back on the global path at 45 m.
KnotChain two_sided() {
  return KnotChain({{0, 0}, {15, 4}, {30, -4}, {45, 0}},
                   {{0.2, 0.5, 0.4, 0.8}, {0.15, 0.45, 0.55, 0.85}, {0.2, 0.6, 0.5, 0.8}});
}

TEST(KnotChainTest, PassesEachKnotParallelWithZeroCurvature) {
  const KnotChain chain = two_sided();
  ASSERT_EQ(chain.segments().size(), 3u);
  for (std::size_t i = 0; i < chain.segments().size(); ++i) {
    const BezierCurve& q = chain.segments()[i];
    for (const double u : {0.0, 1.0}) {
      const Knot& k = chain.knots()[i + static_cast<std::size_t>(u)];
      EXPECT_NEAR(q.point(u).x, k.x_m, 1e-12) << "segment " << i << " u " << u;
      EXPECT_NEAR(q.point(u).y, k.offset_m, 1e-12) << "segment " << i << " u " << u;
      EXPECT_NEAR(q.heading(u), 0.0, 1e-15) << "segment " << i << " u " << u;
      EXPECT_NEAR(q.curvature(u), 0.0, 1e-15) << "segment " << i << " u " << u;
    }
  }
}

TEST(KnotChainTest, TwoKnotsAreThePapersFirstQuintic) {
  // Scenario 1's published curve (docs/model.md §7): Q1 from (0, 0) to (10, 5.227).
  const AvoidanceParams p{0.967, 4.281, 4.055, 8.420, 5.227};
  const AvoidancePath paper({0.0, 10.0}, p);
  const KnotChain chain({{0, 0}, {10, p.h}}, {{p.x1 / 10, p.x2 / 10, p.x3 / 10, p.x4 / 10}});
  const std::vector<Vec2>& a = chain.segments()[0].control_points();
  const std::vector<Vec2>& b = paper.first().control_points();
  for (std::size_t i = 0; i < 6; ++i) {
    EXPECT_NEAR(a[i].x, b[i].x, 1e-12) << "P" << i;
    EXPECT_DOUBLE_EQ(a[i].y, b[i].y) << "P" << i;
  }
  EXPECT_NEAR(chain.max_abs_curvature().value, paper.first().max_abs_curvature().value, 1e-12);
  EXPECT_NEAR(chain.length(), paper.first().arc_length(), 1e-12);
}

TEST(KnotChainTest, ExtremesBoundDenseSamplesOnRandomChains) {
  std::mt19937_64 rng(16);
  std::uniform_real_distribution<double> share(0.02, 0.98), offset(-8, 8), gap(3, 30);
  const Vec2 risk{20.0, 1.5};
  for (int trial = 0; trial < 40; ++trial) {
    std::vector<Knot> knots{{0, 0}};
    std::vector<SegmentShape> shapes;
    const int segments = 2 + trial % 4;
    for (int i = 0; i < segments; ++i) {
      knots.push_back({knots.back().x_m + gap(rng), i + 1 == segments ? 0.0 : offset(rng)});
      double s[4] = {share(rng), share(rng), share(rng), share(rng)};
      std::sort(s, s + 2), std::sort(s + 2, s + 4);
      shapes.push_back({s[0], s[1], s[2], s[3]});
    }
    const KnotChain chain(knots, shapes);
    double k = 0, heading = 0, distance = INFINITY, offset_max = 0;
    for (const BezierCurve& q : chain.segments()) {
      for (int i = 0; i <= 4000; ++i) {
        const double u = i / 4000.0;
        k = std::max(k, std::abs(q.curvature(u)));
        heading = std::max(heading, std::abs(q.heading(u)));
        distance = std::min(distance, riskpath::distance(q.point(u), risk));
        offset_max = std::max(offset_max, std::abs(q.point(u).y));
      }
    }
    // The exact extremes are at least the samples' (and close to them: the samples are dense).
    EXPECT_GE(chain.max_abs_curvature().value, k * (1 - 1e-12)) << trial;
    EXPECT_LE(chain.max_abs_curvature().value, k * 1.05 + 1e-9) << trial;
    EXPECT_GE(chain.max_abs_heading().value, heading * (1 - 1e-12)) << trial;
    EXPECT_NEAR(chain.max_abs_heading().value, heading, 1e-3) << trial;
    EXPECT_LE(chain.min_distance_to(risk).value, distance * (1 + 1e-12)) << trial;
    EXPECT_NEAR(chain.min_distance_to(risk).value, distance, 1e-2) << trial;  // samples <= ~8 mm apart
    EXPECT_GE(chain.max_abs_offset(), offset_max * (1 - 1e-12)) << trial;
    // The extreme's u names its segment: segment floor(u) at u - floor(u).
    const CurveExtremum e = chain.max_abs_curvature();
    const std::size_t i = std::min(chain.segments().size() - 1, static_cast<std::size_t>(e.u));
    EXPECT_NEAR(std::abs(chain.segments()[i].curvature(e.u - static_cast<double>(i))), e.value, 1e-9 * e.value) << trial;
  }
}

TEST(KnotChainTest, SamplesRunOnAcrossKnotsAtOneSpacing) {
  const KnotChain chain = two_sided();
  const double spacing = 0.5;
  const std::vector<PathSample> s = chain.sample(spacing);
  ASSERT_GE(s.size(), 3u);
  EXPECT_DOUBLE_EQ(s.front().position.x, 0.0);
  EXPECT_NEAR(s.back().position.x, 45.0, 1e-12);
  EXPECT_NEAR(s.back().s, chain.length(), 1e-9);
  // Every sample on the grid of the spacing, but the knots (each segment's end is a sample).
  std::vector<double> knot_s{0.0};
  for (const BezierCurve& q : chain.segments()) knot_s.push_back(knot_s.back() + q.arc_length());
  int at_knots = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (i > 0) EXPECT_LE(s[i].s - s[i - 1].s, spacing + 1e-9) << i;
    const double grid = std::round(s[i].s / spacing) * spacing;
    const bool on_knot = std::any_of(knot_s.begin(), knot_s.end(), [&](double k) { return std::abs(s[i].s - k) < 1e-9; });
    at_knots += on_knot;
    EXPECT_TRUE(on_knot || std::abs(s[i].s - grid) < 1e-9) << i << " s " << s[i].s;
  }
  EXPECT_EQ(at_knots, 4);
}

TEST(KnotChainTest, AStartStateIsTakenOnByTheFirstSegment) {
  // P0 at the first knot's offset, with the start's heading and curvature, on random shapes;
  // the knots after it still parallel with zero curvature.
  std::mt19937_64 rng(15);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 50; ++trial) {
    ChainStart start;
    start.heading_rad = (unit(rng) - 0.5) * 1.6;
    start.curvature = (unit(rng) - 0.5) * 0.6;
    const double p1 = 0.05 + 0.4 * unit(rng), p2 = p1 + 0.05 + 0.4 * unit(rng);
    const KnotChain chain({{0, -1.5}, {12, 3}, {30, 0}}, {{p1, p2, 0.5, 0.8}, {0.2, 0.5, 0.5, 0.8}}, start);
    const BezierCurve& q = chain.segments().front();
    EXPECT_NEAR(q.point(0).y, -1.5, 1e-12) << trial;
    EXPECT_NEAR(q.heading(0), start.heading_rad, 1e-9) << trial;
    EXPECT_NEAR(q.curvature(0), start.curvature, 1e-9) << trial;
    EXPECT_NEAR(q.heading(1), 0.0, 1e-15) << trial;
    EXPECT_NEAR(q.curvature(1), 0.0, 1e-15) << trial;
    double widest = 0.0;
    for (int i = 0; i <= 1000; ++i) widest = std::max(widest, std::abs(q.point(i / 1000.0).y));
    EXPECT_LE(widest, chain.max_abs_offset() * (1 + 1e-12)) << trial;  // the hull bound holds
  }
}

TEST(KnotChainTest, AStartStateOnABendHasItsHeadingFromTheRoadAndItsCurvatureInThePlane) {
  // A road turning left on a 40 m circle: P2 sets the curvature in the plane, not in (s, d), the
  // start's curvature counted from that of the road's parallel at its offset.
  std::vector<Vec2> v;
  for (int i = -10; i <= 80; ++i) v.push_back({40.0 * std::sin(i / 40.0), 40.0 * (1 - std::cos(i / 40.0))});
  const Road road(v, {0, 0});
  for (const auto& [offset, heading, curvature] :
       {std::tuple{0.8, 0.2, -0.05}, std::tuple{-2.0, -0.35, 0.12}, std::tuple{0.0, 0.0, 0.08}, std::tuple{1.5, 0.0, 0.0}}) {
    const RoadPoint at = road.at(0.0);
    const ChainStart start{heading, curvature, at.curvature, at.curvature_rate};
    const KnotChain chain({{0, offset}, {15, 2}, {35, 0}}, {{0.2, 0.45, 0.55, 0.8}, {0.2, 0.5, 0.5, 0.8}}, start);
    const std::vector<PathSample> w = chain.sample_on(road, 0.05);
    EXPECT_NEAR(w.front().road->offset_m, offset, 1e-12);
    EXPECT_NEAR(w.front().heading, heading, 1e-9);
    EXPECT_NEAR(w.front().curvature, curvature + at.curvature / (1 - at.curvature * offset), 1e-9);
  }
}

TEST(KnotChainTest, BadKnotsNameTheField) {
  EXPECT_THROW(KnotChain({{0, 0}}, {}), Error);
  EXPECT_THROW(KnotChain({{0, 0}, {10, 1}}, {}), Error);
  try {
    KnotChain({{0, 0}, {10, 1}, {10, 0}}, {{}, {}});
    FAIL() << "no error for equal abscissae";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("knots[2].x_m"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace riskpath
