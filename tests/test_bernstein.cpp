// Polynomials in Bernstein form (geometry/detail/bernstein.hpp): real-root isolation against
// polynomials built from known roots, the exact searches' ground (curvature critical points).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "geometry/detail/bernstein.hpp"

namespace riskpath {
namespace {

/// prod (u - r) in Bernstein form: each linear factor u - r has the coefficients {-r, 1 - r}.
detail::Bernstein with_roots(const std::vector<double>& roots) {
  detail::Bernstein p = {1.0};
  for (double r : roots) p = detail::bernstein_product(p, {-r, 1.0 - r});
  return p;
}

TEST(BernsteinTest, RootsOfKnownFactorsAreFoundToNearFullPrecision) {
  // Seeded sweep: 2 to 14 simple roots at least 0.02 apart, among them roots within 1e-6 of an
  // end (where the avoidance curve's curvature spikes live), each found once: inside to 1e-10
  // (the product's rounded coefficients move its roots by up to 3.6e-11 at degree 14), near an
  // end to 1e-8 of the distance from it or 4 ulp.
  std::mt19937_64 rng(20261223);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    const int count = 2 + trial % 13;
    std::vector<double> roots;
    if (trial % 3 == 0) roots.push_back(1e-7 * (1.0 + unit(rng)));
    if (trial % 5 == 0) roots.push_back(1.0 - 1e-7 * (1.0 + unit(rng)));
    while (static_cast<int>(roots.size()) < count) {
      const double r = 0.01 + 0.98 * unit(rng);
      if (std::all_of(roots.begin(), roots.end(), [r](double q) { return std::abs(q - r) >= 0.02; })) roots.push_back(r);
    }
    std::sort(roots.begin(), roots.end());
    const std::vector<double> found = detail::bernstein_roots(with_roots(roots));
    ASSERT_EQ(found.size(), roots.size()) << "trial " << trial;
    for (std::size_t i = 0; i < roots.size(); ++i) {
      const double from_end = std::min(roots[i], 1.0 - roots[i]);
      const double tolerance = from_end < 1e-5 ? std::max(1e-8 * from_end, 4.0 * std::numeric_limits<double>::epsilon()) : 1e-10;
      EXPECT_NEAR(found[i], roots[i], tolerance) << "trial " << trial << " root " << i;
    }
  }
}

TEST(BernsteinTest, NonFiniteCoefficientsEndWithoutThrowing) {
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  for (const detail::Bernstein& p : {detail::Bernstein{nan, -1.0, 1.0}, detail::Bernstein{-1.0, 2.0, inf},
                                     detail::Bernstein{1.0, nan, -1.0}}) {
    EXPECT_NO_THROW(detail::bernstein_roots(p));
  }
}

}  // namespace
}  // namespace riskpath
