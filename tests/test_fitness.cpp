// Fitness and constraint report (paper §5.2.2, docs/model.md §5) and problem validation.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <numbers>
#include <optional>
#include <random>

#include "geometry/detail/gauss_legendre.hpp"
#include "model/detail/batch_exp.hpp"
#include "riskpath/error.hpp"
#include "riskpath/geometry/avoidance_path.hpp"
#include "riskpath/model/fitness.hpp"
#include "riskpath/model/margins.hpp"

namespace riskpath {
namespace {

constexpr double deg = 180.0 / std::numbers::pi;

PlanningProblem paper_problem(Vec2 risk) {
  PlanningProblem p;
  p.risks = {{risk, 1.0, 0.02}};
  p.vehicle.max_lateral_accel_mps2 = 4.0;  // 0.4 g with g = 10
  p.vehicle.curvature_model = CurvatureModel::paper;
  return p;
}

bool has_violation(const Evaluation& e, const std::string& limit) {
  for (const Violation& v : e.violations)
    if (v.limit == limit) return true;
  return false;
}

TEST(FitnessTest, PublishedScenario1IsFeasibleUnderThePapersLimit) {
  const Fitness f(paper_problem({10, 0}));
  const Evaluation e = f.evaluate({0.967, 4.281, 4.055, 8.420, 5.227});
  EXPECT_TRUE(e.feasible());
  EXPECT_EQ(e.violation, 0.0);
  EXPECT_NEAR(e.metrics.risk, 21.6041, 5e-5);  // edge distance, the default
  EXPECT_DOUBLE_EQ(e.paper_fitness(), e.metrics.risk);
  EXPECT_NEAR(e.metrics.length_m, 23.3322, 1e-4);
  EXPECT_NEAR(e.metrics.travel_time_s, 5.83, 5e-3);  // paper: 5.83 s at 4 m/s
  EXPECT_NEAR(e.metrics.max_heading_rad * deg, 44.834, 1e-3);
  EXPECT_NEAR(e.metrics.max_lateral_accel_mps2, 16 * 0.29291, 1e-4);
}

TEST(FitnessTest, PublishedScenario1BreaksTheConsistentLimit) {
  PlanningProblem p = paper_problem({10, 0});
  p.vehicle.curvature_model = CurvatureModel::lateral_accel;
  p.vehicle.max_lateral_accel_mps2 = 0.4 * standard_gravity_mps2;
  const Evaluation e = Fitness(p).evaluate({0.967, 4.281, 4.055, 8.420, 5.227});
  ASSERT_FALSE(e.feasible());
  ASSERT_EQ(e.violations.size(), 1u);
  EXPECT_EQ(e.violations[0].limit, "max_curvature");
  EXPECT_NEAR(e.violations[0].value, 0.29291, 1e-5);
  EXPECT_NEAR(e.violations[0].bound, 0.2452, 1e-4);
  EXPECT_GT(e.violation, 0.0);
  EXPECT_EQ(e.paper_fitness(), 0.0);
}

TEST(FitnessTest, EachLimitIsReportedWithValueAndBound) {
  const Fitness f(paper_problem({10, 0}));
  // Too close: h = 1 passes 1 m from the centre, inside the 2.7 m circle.
  const Evaluation close = f.evaluate({1.0, 4.0, 5.0, 8.0, 1.0});
  EXPECT_TRUE(has_violation(close, "min_distance"));
  // Out of order: x1 > x2 (Fit4).
  const Evaluation order = f.evaluate({4.0, 1.0, 5.0, 8.0, 5.0});
  EXPECT_TRUE(has_violation(order, "ordering"));
  // Steep: a 7 m offset within 10 m needs more than 45 deg.
  const Evaluation steep = f.evaluate({1.0, 2.0, 3.0, 9.0, 7.0});
  EXPECT_TRUE(has_violation(steep, "max_heading"));
  EXPECT_TRUE(has_violation(steep, "max_curvature"));
  for (const Evaluation* e : {&close, &order, &steep}) {
    EXPECT_FALSE(e->feasible());
    EXPECT_GT(e->violation, 0.0);
    for (const Violation& v : e->violations) EXPECT_FALSE(v.describe().empty());
  }
  // Outside an explicit corridor.
  PlanningProblem narrow = paper_problem({10, 0});
  narrow.corridor = Corridor{3.0, 3.0};
  EXPECT_TRUE(has_violation(Fitness(narrow).evaluate({0.967, 4.281, 4.055, 8.420, 5.227}), "corridor"));
}

TEST(FitnessTest, BoundaryCasesCountAsBroken) {
  const Fitness f(paper_problem({10, 0}));
  // x1 == x0 breaks the strict x0 < x1 of Fit4, however slightly.
  const Evaluation e = f.evaluate({0.0, 4.281, 4.055, 8.420, 5.227});
  EXPECT_TRUE(has_violation(e, "ordering"));
  EXPECT_GT(e.violation, 0.0);
}

TEST(FitnessTest, ANearlyOrderedCandidateIsScoredAsItsCurve) {
  // Regression (issue #12): a candidate with x2 a hair below x1 scored as "out of order" with no
  // objective, a cliff beside the optimal paths that lie on x1 = x2, where COBYLA stalled. Within
  // the tolerance it has its curve's risk and margins, and the order as a small violation.
  const Fitness f(paper_problem({10, 0}));
  const double span = 10.0;
  const std::vector<double> edge = {2.0, 2.0 + 1e-6, 6.0, 8.0, 4.0};
  std::vector<double> crossed = edge;
  crossed[1] = crossed[0] - 1e-4 * span;
  const Score on = f.score(edge), past = f.score(crossed);
  EXPECT_GT(past.violation, on.violation);
  EXPECT_LT(past.violation, on.violation + 1e-3);
  EXPECT_GT(past.margins[4], 0.0);
  EXPECT_NEAR(past.objective / on.objective, 1.0, 1e-3);
  for (std::size_t m = 0; m < 4; ++m) EXPECT_NEAR(past.margins[m], on.margins[m], 1e-2) << "margin " << m;
  // Farther out of order, behind every ordered candidate as before.
  crossed[1] = crossed[0] - 1e-2 * span;
  EXPECT_GE(f.score(crossed).violation, 1.0);
  // The end legs stay strict: x1 at or before x0 is a cusp.
  EXPECT_GE(f.score({-1e-6, 2.0, 6.0, 8.0, 4.0}).violation, 1.0);
}

TEST(FitnessTest, ScoreAgreesWithTheFullReport) {
  const Fitness f(paper_problem({8, -6}));
  std::mt19937_64 rng(99);
  const Bounds& b = f.bounds();
  int feasible = 0;
  for (int i = 0; i < 400; ++i) {
    std::vector<double> genes(5);
    for (int j = 0; j < 5; ++j) genes[j] = std::uniform_real_distribution<double>(b.lower[j], b.upper[j])(rng);
    // Half the candidates ordered, so that some are feasible.
    if (i % 2 == 0) {
      std::sort(genes.begin(), genes.begin() + 2);
      std::sort(genes.begin() + 2, genes.begin() + 4);
    }
    const Score s = f.score(genes);
    const Evaluation e = f.evaluate(Fitness::to_params(genes));
    EXPECT_EQ(s.feasible(), e.feasible()) << i;
    if (e.feasible()) {
      ++feasible;
      // The score's 16-node Gauss-Legendre risk against the adaptive integral: within 1e-3 on
      // arbitrary candidates (see the near-optimum test for the accuracy that decides plans).
      EXPECT_NEAR(s.objective / e.metrics.risk, 1.0, 1e-3) << i;
      EXPECT_LE(s.margin, 0.0) << i;
    } else {
      EXPECT_GT(s.margin, 0.0) << i;
    }
  }
  EXPECT_GT(feasible, 0);
}

TEST(FitnessTest, ScoreNeverPassesWhatTheExactReportRejects) {
  // Seeded random problems and candidates, most of them backtracking (x3 < x2), many with short
  // end legs: a candidate the fast score calls feasible must pass the exact report, or break it by
  // at most 1e-6 relative. RISKPATH_SCORE_CHECK_PROBLEMS raises the count (160 x 5000 = 800,000
  // candidates by hand: none broke it).
  const char* env = std::getenv("RISKPATH_SCORE_CHECK_PROBLEMS");
  const int problems = env ? std::atoi(env) : 6;
  std::mt19937_64 rng(777);
  const auto uniform = [&rng](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
  int feasible = 0, backtracking = 0;
  for (int pi = 0; pi < problems; ++pi) {
    PlanningProblem p;
    p.risks = {{{uniform(5, 40), uniform(-8, 8)}, uniform(0.1, 5), uniform(0.005, 0.3)}};
    p.vehicle.wheelbase_m = uniform(1, 5);
    p.vehicle.radius_m = uniform(0.5, 3);
    p.vehicle.max_lateral_accel_mps2 = uniform(1, 8);
    p.vehicle.speed_mps = uniform(1, 10);
    p.vehicle.max_heading_rad = uniform(0.3, 1.2);
    p.risk_distance = pi % 2 ? RiskDistance::edge : RiskDistance::center;
    if (pi % 3 == 1) p.vehicle.max_steer_rate_rad_s = uniform(0.3, 3.0);  // the steering rate too
    if (pi % 2 == 1)  // and a start off the global path
      p.start_state = {uniform(-2, 2), uniform(-0.5, 0.5) * p.vehicle.max_heading_rad, uniform(-0.5, 0.5) * max_curvature(p.vehicle)};
    std::optional<Fitness> f;
    try {
      f.emplace(p);
    } catch (const Error&) {
      continue;
    }
    const Bounds& b = f->bounds();
    for (int i = 0; i < 5000; ++i) {
      std::vector<double> g(5);
      for (int j = 0; j < 5; ++j) g[j] = uniform(b.lower[j], b.upper[j]);
      std::sort(g.begin(), g.begin() + 2);
      if (i % 2 == 1) std::sort(g.begin() + 2, g.begin() + 4);
      else if (g[2] > g[3]) std::swap(g[2], g[3]);
      if (i % 4 == 0) {  // P3 behind P2
        g[2] = uniform(b.lower[2], g[1]);
        g[3] = std::max(g[3], g[2] + 1e-3);
      }
      backtracking += g[2] < g[1];
      const Evaluation e = f->evaluate(Fitness::to_params(g));
      feasible += e.feasible();
      if (e.feasible() || !f->score(g).feasible()) continue;
      for (const Violation& v : e.violations) {
        const double over = v.limit == "min_distance" ? 1 - v.value / v.bound : v.value / v.bound - 1;
        EXPECT_LE(over, 1e-6) << "problem " << pi << " candidate " << i << ": " << v.describe();
      }
    }
  }
  EXPECT_GT(feasible, 100 * problems);
  EXPECT_GT(backtracking, 2500 * problems);
}

TEST(FitnessTest, BatchExpIsWithinTwoUlpOfStdExp) {
  // The fast scorer's vectorised e^x (risk integrand): seeded exponents over the whole range it
  // computes itself, [-708, 0], then the ends and what it hands to std::exp (below -708, NaN).
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> wide(-708.0, 0.0), narrow(-2.0, 0.0);
  double worst = 0.0;
  for (int batch = 0; batch < 20000; ++batch) {
    double in[16], out[16];
    for (double& x : in) x = batch % 2 ? wide(rng) : narrow(rng);
    if (batch == 0) {
      const double ends[] = {0.0, -0.0, -1e-300, -708.0, -0.5 * std::numbers::ln2, -708.0001, -745.0, -800.0,
                             -INFINITY, NAN};
      std::copy(std::begin(ends), std::end(ends), in);
    }
    detail::batch_exp(in, out);
    for (int i = 0; i < 16; ++i) {
      const double expected = std::exp(in[i]);
      if (std::isnan(in[i])) {
        EXPECT_TRUE(std::isnan(out[i]));
      } else if (!(in[i] >= -708.0)) {
        EXPECT_EQ(out[i], expected) << in[i];
      } else {
        const double ulp = std::nextafter(expected, INFINITY) - expected;
        worst = std::max(worst, std::abs(out[i] - expected) / ulp);
      }
    }
  }
  EXPECT_LE(worst, 2.0);
}

TEST(FitnessTest, ScoreIsAccurateNearTheOptimum) {
  // Candidates within 5 cm of good paths of the paper's scenarios: the score's limits and risk
  // must match the exact report there, the risk to 1e-9.
  struct Case {
    Vec2 risk;
    std::vector<double> good;
  };
  int near_curvature = 0, near_clearance = 0;  // feasible candidates near each limit
  for (const Case& c : {Case{{10, 0}, {0.7225, 2.0928, 7.3079, 9.4809, 2.7001}},
                        Case{{8, -6}, {0.2522, 1.2708, 2.0083, 7.9611, 0.5669}}}) {
    const Fitness f(paper_problem(c.risk));
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> jitter(-0.05, 0.05);
    int feasible = 0;
    for (int i = 0; i < 2000; ++i) {
      std::vector<double> genes = c.good;
      for (double& g : genes) g += jitter(rng);
      const Score s = f.score(genes);
      const Evaluation e = f.evaluate(Fitness::to_params(genes));
      ASSERT_EQ(s.feasible(), e.feasible()) << i;
      if (!e.feasible()) continue;
      ++feasible;
      EXPECT_NEAR(s.objective / e.metrics.risk, 1.0, 1e-9) << i;
      // Near a limit the score's extrema match the exact ones (the core issue: 1e-6 relative).
      const double k = (std::max(s.margins[0], s.margins[1]) + 1.0) * f.max_curvature();
      const double d = (1.0 - s.margins[3]) * f.problem().vehicle.radius_m;
      if (e.metrics.max_curvature > 0.8 * f.max_curvature()) {
        EXPECT_NEAR(k / e.metrics.max_curvature, 1.0, 1e-6) << i;
        ++near_curvature;
      }
      if (e.metrics.min_distance_m < 1.05 * f.problem().vehicle.radius_m) {
        EXPECT_NEAR(d / e.metrics.min_distance_m, 1.0, 1e-6) << i;
        ++near_clearance;
      }
    }
    EXPECT_GT(feasible, 100);
  }
  EXPECT_GT(near_curvature, 100);
  EXPECT_GT(near_clearance, 100);
}

TEST(FitnessTest, ScoreMatchesTheExactReportOnTheCurvatureLimit) {
  // Candidates placed on the curvature limit (bisection on x1 until the exact peak is k_max to
  // ~1e-15): there the fast score's curvature must be the exact report's to 1e-13, or optimisers
  // that push to the limit end on candidates the exact check rejects (1e-10 did that to pagmo).
  const Fitness f(paper_problem({10, 0}));
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> jitter(-0.05, 0.05);
  int on_limit = 0;
  for (int trial = 0; trial < 40; ++trial) {
    std::vector<double> genes = {0.7225, 2.0928, 7.3079, 9.4809, 2.7001};
    for (std::size_t g = 1; g < genes.size(); ++g) genes[g] += jitter(rng);
    const auto excess_at = [&](double x1) {
      genes[0] = x1;
      return f.evaluate(Fitness::to_params(genes)).metrics.max_curvature - f.max_curvature();
    };
    double lo = 0.3, hi = 1.5;  // a shorter first leg turns harder
    if (!(excess_at(lo) > 0.0 && excess_at(hi) < 0.0)) continue;
    for (int it = 0; it < 80; ++it) (excess_at(0.5 * (lo + hi)) > 0.0 ? lo : hi) = 0.5 * (lo + hi);
    genes[0] = hi;
    const Score s = f.score(genes);
    const Evaluation e = f.evaluate(Fitness::to_params(genes));
    ASSERT_NEAR(e.metrics.max_curvature / f.max_curvature(), 1.0, 1e-14) << trial;
    EXPECT_NEAR((std::max(s.margins[0], s.margins[1]) + 1.0) * f.max_curvature() / e.metrics.max_curvature, 1.0, 1e-13)
        << trial;
    ++on_limit;
  }
  EXPECT_GT(on_limit, 20);
}

TEST(FitnessTest, CurvatureSampledJustPastTheLimitIsRefined) {
  // Regression: a broad curvature peak between two nodes whose samples sat 1.6e-5 past the limit
  // while the true peak was 5% past it. Unrefined past the limit, the score reported 1.6e-5 of
  // violation, and a local optimiser that follows the margins was drawn there (a 2% worse plan).
  PlanningProblem p;
  p.risks = {{{45.572467776724004, 0.0}, 6.4381637147640385, 0.21506563226105552}};
  p.vehicle.wheelbase_m = 2.5903900357510792;
  p.vehicle.speed_mps = 5.979879578308176;
  p.vehicle.radius_m = 3.0446072020471684;
  p.vehicle.max_heading_rad = 0.60180576860303281;
  p.vehicle.max_curvature = 0.059465978454487485;
  const Fitness f(p);
  const double x5 = p.risks.front().position.x;
  const std::vector<double> genes = {0.11938 * x5, 0.31158 * x5, 0.68841 * x5, 0.88062 * x5, 21.06079 * (1 - 1e-5)};
  const Score s = f.score(genes);
  const Evaluation e = f.evaluate(Fitness::to_params(genes));
  ASSERT_GT(e.metrics.max_curvature, 1.05 * f.max_curvature());
  const double k = (std::max(s.margins[0], s.margins[1]) + 1.0) * f.max_curvature();
  EXPECT_NEAR(k / e.metrics.max_curvature, 1.0, 1e-9);
  EXPECT_NEAR(s.violation, e.violation, 1e-9);
}

/// The largest k > 0 and the largest -k of a curve, independently of the scorer: 20001 uniform
/// samples plus geometric ladders to 1e-12 at both ends (where a short leg makes a narrow spike),
/// each local maximum of |k| then refined by golden-section search between its neighbours.
std::pair<double, double> lobe_maxima(const BezierCurve& q) {
  std::vector<double> u;
  for (int j = 0; j <= 20000; ++j) u.push_back(j / 20000.0);
  for (double t = 1e-5; t > 1e-12; t *= 0.5) u.push_back(t), u.push_back(1.0 - t);
  std::sort(u.begin(), u.end());
  double best[2] = {0.0, 0.0};
  const auto abs_k = [&q](double at) { return std::abs(q.curvature(at)); };
  for (std::size_t j = 1; j + 1 < u.size(); ++j) {
    if (!(abs_k(u[j]) >= abs_k(u[j - 1]) && abs_k(u[j]) >= abs_k(u[j + 1]))) continue;
    double a = u[j - 1], b = u[j + 1];
    constexpr double r = 0.6180339887498949;
    for (int it = 0; it < 80; ++it) {
      const double c = b - r * (b - a), d = a + r * (b - a);
      (abs_k(c) > abs_k(d) ? b : a) = abs_k(c) > abs_k(d) ? d : c;
    }
    const double at = 0.5 * (a + b), k = q.curvature(at);
    best[k > 0 ? 0 : 1] = std::max(best[k > 0 ? 0 : 1], std::abs(k));
  }
  return {best[0], best[1]};
}

TEST(FitnessTest, CurvatureMarginsFollowEachTurningDirection) {
  // margins[0] is the largest curvature where the path turns left (k > 0), margins[1] where it
  // turns right, each as a share of the limit: checked against an independent search for each
  // (lobe_maxima) near good paths, where both lobes are near the limit, below the 1.25 k_max up to
  // which the score refines them.
  struct Case {
    Vec2 risk;
    std::vector<double> good;
  };
  int checked = 0;
  for (const Case& c : {Case{{10, 0}, {0.7225, 2.0928, 7.3079, 9.4809, 2.7001}},
                        Case{{8, -6}, {0.2522, 1.2708, 2.0083, 7.9611, 0.5669}}}) {
    const Fitness f(paper_problem(c.risk));
    std::mt19937_64 rng(9);
    std::uniform_real_distribution<double> jitter(-0.05, 0.05);
    for (int i = 0; i < 200; ++i) {
      std::vector<double> genes = c.good;
      for (double& g : genes) g += jitter(rng);
      const Score s = f.score(genes);
      if (s.violation >= 1.0) continue;  // out of order: no curvature is computed
      const auto [left, right] = lobe_maxima(AvoidancePath(f.anchor(), Fitness::to_params(genes)).first());
      if (std::min(left, right) < 0.85 * f.max_curvature() || std::max(left, right) > 1.2 * f.max_curvature()) continue;
      EXPECT_NEAR((s.margins[0] + 1.0) * f.max_curvature() / left, 1.0, 1e-6) << i;
      EXPECT_NEAR((s.margins[1] + 1.0) * f.max_curvature() / right, 1.0, 1e-6) << i;
      ++checked;
    }
  }
  EXPECT_GT(checked, 100);
}

/// Dense independent maxima of |k| and |heading| in each window of Q1's u (closed at both ends),
/// 100 001 uniform samples.
struct DenseWindows {
  std::array<double, margin_windows> k{}, heading{};
};

DenseWindows dense_windows(const BezierCurve& q) {
  DenseWindows d;
  for (int j = 0; j <= 100000; ++j) {
    const double u = j / 100000.0;
    const auto at = static_cast<std::size_t>(std::lround(u * 100000.0));
    for (std::size_t w = 0; w < margin_windows; ++w) {
      if (at < w * 10000 || at > (w + 1) * 10000) continue;
      d.k[w] = std::max(d.k[w], std::abs(q.curvature(u)));
      d.heading[w] = std::max(d.heading[w], std::abs(q.heading(u)));
    }
  }
  return d;
}

/// The window of Q1's u, as the scorer counts it.
std::size_t window_of_u(double u) { return std::min<std::size_t>(margin_windows - 1, static_cast<std::size_t>(u * margin_windows)); }

/// The heading a window's margin stands for: 2 atan((m + 1) tan(limit / 2)).
double window_heading(double margin, double limit) { return 2.0 * std::atan((margin + 1.0) * std::tan(0.5 * limit)); }

TEST(FitnessTest, CurvatureAndHeadingMarginsPerWindowOfU) {
  // The per-window margins (model/fitness.hpp), checked against dense independent samples near
  // good paths: the largest window is the limit's own margin; no window claims more than the curve
  // reaches in it; every curvature peak above 0.85 k_max and the largest heading are held by the
  // window they lie in; every heading window holds at least the curve's heading at its two edges
  // and at the Gauss-Legendre nodes inside it.
  const detail::GaussLegendreRule rule = detail::gauss_legendre(16);
  int held_peaks = 0;
  for (const auto& [risk, good] : {std::pair<Vec2, std::vector<double>>{{10, 0}, {0.7225, 2.0928, 7.3079, 9.4809, 2.7001}},
                                   std::pair<Vec2, std::vector<double>>{{8, -6}, {0.2522, 1.2708, 2.0083, 7.9611, 0.5669}}}) {
    const Fitness f(paper_problem(risk));
    const double k_max = f.max_curvature(), limit = f.problem().vehicle.max_heading_rad;
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> jitter(-0.05, 0.05);
    for (int i = 0; i < 100; ++i) {
      std::vector<double> genes = good;
      for (double& g : genes) g += jitter(rng);
      const Score s = f.score(genes);
      if (s.violation >= 1.0) continue;  // out of order: no curvature is computed
      const BezierCurve q = AvoidancePath(f.anchor(), Fitness::to_params(genes)).first();
      const DenseWindows dense = dense_windows(q);
      // Past 1.25 k_max the scorer refines no peak (the candidate is far out), and then a window
      // holds its samples only.
      if (*std::max_element(dense.k.begin(), dense.k.end()) > 1.2 * k_max) continue;
      const auto* m = s.margins.data();
      const auto* k_windows = m + first_curvature_window;
      const auto* heading_windows = m + first_heading_window;
      // The windows hold the limits' own maxima; they equal them where those are refined (the
      // windows' edges may show more than the samples of an unrefined maximum).
      const double k_top = *std::max_element(k_windows, k_windows + margin_windows);
      const double heading_top = window_heading(*std::max_element(heading_windows, heading_windows + margin_windows), limit);
      EXPECT_GE(k_top, std::max(m[0], m[1])) << i;
      EXPECT_GE(heading_top, (m[2] + 1.0) * limit * (1.0 - 1e-12)) << i;
      if (*std::max_element(dense.k.begin(), dense.k.end()) > 0.85 * k_max) EXPECT_DOUBLE_EQ(k_top, std::max(m[0], m[1])) << i;
      if (*std::max_element(dense.heading.begin(), dense.heading.end()) > 0.9 * limit)
        EXPECT_NEAR(heading_top, (m[2] + 1.0) * limit, 1e-12) << i;
      const auto top = static_cast<std::size_t>(std::max_element(dense.heading.begin(), dense.heading.end()) - dense.heading.begin());
      for (std::size_t w = 0; w < margin_windows; ++w) {
        const double k = (k_windows[w] + 1.0) * k_max, heading = window_heading(heading_windows[w], limit);
        // The dense samples, 1e-5 apart in u, fall short of a refined peak by up to ~1e-6.
        EXPECT_LE(k, dense.k[w] * (1.0 + 1e-5)) << i << " window " << w;
        EXPECT_LE(heading, dense.heading[w] * (1.0 + 1e-5)) << i << " window " << w;
        if (dense.k[w] > 0.85 * k_max) {
          EXPECT_GE(k, dense.k[w] * (1.0 - 1e-6)) << i << " window " << w;
          ++held_peaks;
        }
        if (w == top && dense.heading[w] > 0.9 * limit) EXPECT_GE(heading, dense.heading[w] * (1.0 - 1e-6)) << i;
        double least = std::max(std::abs(q.heading(0.1 * w)), std::abs(q.heading(0.1 * (w + 1))));
        for (double u : rule.nodes)
          if (u >= 0.1 * w && u < 0.1 * (w + 1)) least = std::max(least, std::abs(q.heading(u)));
        EXPECT_GE(heading, least * (1.0 - 1e-9)) << i << " window " << w;
      }
    }
  }
  EXPECT_GT(held_peaks, 100);
}

TEST(FitnessTest, HeadingWindowPastNinetyDegreesHasAPositiveMargin) {
  // Where x' < 0 (P2 near the risk, P3 and P4 back near the start: the curve runs backwards, a
  // heading past 90 deg), the windows that hold it have positive heading margins, finite;
  // tan(heading / 2) keeps them monotone in the heading there.
  const Fitness f(paper_problem({10, 0}));
  int past = 0;
  for (const double x3 : {0.01, 0.05, 0.1}) {
    const std::vector<double> genes = {x3, 10.0 - x3, x3, 2.0 * x3, 2.0};
    const Score s = f.score(genes);
    ASSERT_LE(s.margins[4], 0.0);  // in Fit4's order
    const BezierCurve q = AvoidancePath(f.anchor(), Fitness::to_params(genes)).first();
    const DenseWindows dense = dense_windows(q);
    for (std::size_t w = 0; w < margin_windows; ++w) {
      const double m = s.margins[first_heading_window + w];
      EXPECT_TRUE(std::isfinite(m)) << x3 << " window " << w;
      if (dense.heading[w] > 0.5 * std::numbers::pi + 0.05) {
        EXPECT_GT(m, 0.0) << x3 << " window " << w;
        ++past;
      }
    }
  }
  EXPECT_GE(past, 3);
}

TEST(FitnessTest, SteeringRateIsReportedAndScoredAgainstItsLimit) {
  PlanningProblem p = paper_problem({10, 0});
  const AvoidanceParams a{0.967, 4.281, 4.055, 8.420, 5.227};  // the published path of scenario 1
  const double rate = p.vehicle.speed_mps * path_of(p, a).max_abs_steer_change(p.vehicle.wheelbase_m).value;
  const Evaluation free = Fitness(p).evaluate(a);
  EXPECT_DOUBLE_EQ(free.metrics.max_steer_rate_rad_s, rate);  // reported without a limit too
  EXPECT_EQ(Fitness(p).score(Fitness::to_genes(a)).margins[steer_rate_margin], -1.0);
  for (const double share : {0.5, 2.0}) {  // the limit at half and at twice the path's rate
    p.vehicle.max_steer_rate_rad_s = rate * share;
    const Fitness f(p);
    const Evaluation e = f.evaluate(a);
    const Score s = f.score(Fitness::to_genes(a));
    EXPECT_EQ(has_violation(e, "max_steer_rate"), share < 1.0);
    EXPECT_NEAR(s.margins[steer_rate_margin], 1.0 / share - 1.0, 1e-6) << share;
    if (share < 1.0) {
      EXPECT_FALSE(s.feasible());
      EXPECT_EQ(e.violations.back().describe().rfind("max steering rate ", 0), 0u) << e.violations.back().describe();
      EXPECT_NEAR(e.violations.back().value, rate * deg, 1e-9 * rate * deg);
    }
  }
}

TEST(FitnessTest, SteeringRateMarginsPerWindowOfU) {
  // The steering rate's per-window margins against dense samples of the exact rate: the largest
  // window holds the limit's own margin; no window claims more than the curve reaches in it (its
  // edges included); every peak above 0.85 of the limit is held by its window. At the optimum of
  // a fresh draw's steer-rate-007 (issue #15), three peaks per quintic sit at the limit, in
  // windows 0, 4 and 9. Without a limit every window is -1.
  PlanningProblem p;
  p.risks = {{{7.223243, 1.470122}, 0.191867, 0.3847904}};
  p.vehicle.wheelbase_m = 3.707872, p.vehicle.max_lateral_accel_mps2 = 0.32524 * 9.80665, p.vehicle.speed_mps = 2.578919;
  p.vehicle.radius_m = 1.418679, p.vehicle.max_heading_rad = 32.321392 / deg, p.vehicle.curvature_model = CurvatureModel::paper;
  const std::vector<double> optimum = {1.8802, 2.7476, 4.4768, 5.3412, -1.1341};
  EXPECT_EQ(Fitness(p).score(optimum).margins[first_steer_window + 4], -1.0);
  const double limit = 55.90224 / deg, wheelbase = p.vehicle.wheelbase_m, speed = p.vehicle.speed_mps;
  p.vehicle.max_steer_rate_rad_s = limit;
  const Fitness f(p);
  const Score at_optimum = f.score(optimum);
  for (const std::size_t w : {0, 4, 9}) EXPECT_NEAR(at_optimum.margins[first_steer_window + w], 0.0, 2e-3) << "window " << w;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> jitter(-0.03, 0.03);
  int held_peaks = 0;
  for (int i = 0; i < 60; ++i) {
    std::vector<double> genes = optimum;
    for (double& g : genes) g += jitter(rng);
    const Score s = f.score(genes);
    if (s.violation >= 1.0) continue;
    const BezierCurve q = AvoidancePath(f.anchor(), Fitness::to_params(genes)).first();
    const auto* windows = s.margins.data() + first_steer_window;
    EXPECT_GE(*std::max_element(windows, windows + margin_windows), s.margins[steer_rate_margin]) << i;
    for (std::size_t w = 0; w < margin_windows; ++w) {
      double dense = 0.0;
      for (int k = 0; k <= 10000; ++k)
        dense = std::max(dense, speed * std::abs(q.steer_change(0.1 * w + 1e-5 * k, wheelbase)) / limit);
      const double held = windows[w] + 1.0;
      EXPECT_LE(held, dense * (1.0 + 1e-5)) << i << " window " << w;
      if (dense > 0.85) {
        EXPECT_GE(held, dense * (1.0 - 1e-6)) << i << " window " << w;
        ++held_peaks;
      }
    }
  }
  EXPECT_GT(held_peaks, 100);
}

TEST(FitnessTest, DefaultBoundsFollowTheHeadingLimit) {
  const Fitness f(paper_problem({10, 0}));
  const Bounds& b = f.bounds();
  ASSERT_EQ(b.dimension(), 5u);
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(b.lower[i], 0.0);
    EXPECT_EQ(b.upper[i], 10.0);
  }
  EXPECT_NEAR(b.upper[4], 10.0, 1e-12);  // 10 m tan 45 deg
  EXPECT_NEAR(b.lower[4], -10.0, 1e-12);
}

TEST(FitnessTest, OneRiskTakesTheVehiclesRadiusAsItsKeepOut) {
  // Regression: a keep-out radius on the one risk of the paper's planner would be ignored.
  PlanningProblem p = paper_problem({10, 0});
  p.risks[0].radius_m = 4.0;
  try {
    const Fitness f(p);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("risks[0].radius_m"), std::string::npos) << e.what();
  }
}

TEST(FitnessTest, ValidationRejectsUnavoidableRisks) {
  const auto message = [](Vec2 risk) {
    try {
      validate(paper_problem(risk));
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message({-5, 0}).find("ahead of the start"), std::string::npos);
  EXPECT_NE(message({0, 5}).find("ahead of the start"), std::string::npos);
  EXPECT_NE(message({1, 0}).find("inside the vehicle circle"), std::string::npos);
  // 3 m ahead on the path: within 45 deg no path clears 2.7 m (3 sin 45 = 2.12).
  EXPECT_NE(message({3, 0}).find("too close to avoid"), std::string::npos);
  EXPECT_EQ(message({10, 0}), "");
  EXPECT_EQ(message({3, 3}), "");  // beside the path: stay on it
}

}  // namespace
}  // namespace riskpath
