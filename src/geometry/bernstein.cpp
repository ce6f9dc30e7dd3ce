#include "geometry/detail/bernstein.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>

#include <boost/math/tools/toms748_solve.hpp>

namespace riskpath::detail {
namespace {

double binomial(int n, int k) {
  double r = 1.0;
  for (int i = 1; i <= k; ++i) r = r * (n - k + i) / i;
  return r;
}

// Coefficients on a subinterval, in a fixed buffer (no allocation while isolating roots).
struct Piece {
  static constexpr std::size_t capacity = 32;
  double c[capacity];
  std::size_t n = 0;  // coefficient count (degree + 1)
  double front() const { return c[0]; }
  double back() const { return c[n - 1]; }
};

// Splits p at its midpoint into its Bernstein forms on the two halves.
void split(const Piece& p, Piece& left, Piece& right) {
  left.n = right.n = p.n;
  bernstein_halves(p.c, p.n, left.c, right.c);
}

int sign_changes(const Piece& p) {
  int changes = 0;
  double last = 0.0;
  for (std::size_t i = 0; i < p.n; ++i) {
    const double v = p.c[i];
    if (v == 0.0) continue;
    if (last != 0.0 && (v > 0.0) != (last > 0.0)) ++changes;
    last = v;
  }
  return changes;
}

double value(const Piece& p, double u) {
  double work[Piece::capacity];
  std::copy(p.c, p.c + p.n, work);
  for (std::size_t level = 1; level < p.n; ++level)
    for (std::size_t i = 0; i + level < p.n; ++i) work[i] = (1.0 - u) * work[i] + u * work[i + 1];
  return work[0];
}

// The single root of p on [0, 1] where p(0) and p(1) have opposite signs: TOMS 748 (Alefeld,
// Potra and Shi; Boost.Math), at most 200 evaluations, until the bracket is 2.5e-16 wide (about
// 2 ulp at 1) or 4 ulp of its ends, whichever comes first. (Illinois regula falsi with a
// bisection every 8th step took 100-150 evaluations a root on the suite's slowest plans.)
double bracketed_root(const Piece& p) {
  if (!std::isfinite(p.front()) || !std::isfinite(p.back())) return 0.5;  // no bracket to narrow
  const auto narrow = [](double a, double b) {
    return b - a <= 2.5e-16 || b - a <= 4.0 * std::numeric_limits<double>::epsilon() * std::min(a, b);
  };
  std::uintmax_t evaluations = 200;
  const auto [a, b] = boost::math::tools::toms748_solve([&p](double u) { return value(p, u); }, 0.0, 1.0, p.front(),
                                                        p.back(), narrow, evaluations);
  return 0.5 * (a + b);
}

struct RootSearch {
  std::vector<double> roots;
  int budget = 4000;  // subdivisions, a guard against pathological inputs
};

void isolate(const Piece& p, double lo, double hi, RootSearch& search) {
  const int changes = sign_changes(p);
  if (changes == 0) return;
  const double width = hi - lo;
  if (changes == 1 && p.front() != 0.0 && p.back() != 0.0) {
    search.roots.push_back(lo + width * bracketed_root(p));
    return;
  }
  if (width < 1e-13 || --search.budget <= 0) {
    search.roots.push_back(lo + 0.5 * width);
    return;
  }
  Piece left;
  Piece right;
  split(p, left, right);
  const double mid = lo + 0.5 * width;
  isolate(left, lo, mid, search);
  isolate(right, mid, hi, search);
}

}  // namespace

void bernstein_halves(const double* c, std::size_t n, double* left, double* right) {
  double work[Piece::capacity];
  std::copy(c, c + n, work);
  for (std::size_t level = 0; level < n; ++level) {
    left[level] = work[0];
    right[n - 1 - level] = work[n - 1 - level];
    for (std::size_t i = 0; i + 1 < n - level; ++i) work[i] = 0.5 * (work[i] + work[i + 1]);
  }
}

Bernstein bernstein_derivative(const Bernstein& c) {
  const int n = static_cast<int>(c.size()) - 1;
  if (n <= 0) return {0.0};
  Bernstein d(n);
  for (int i = 0; i < n; ++i) d[i] = n * (c[i + 1] - c[i]);
  return d;
}

Bernstein bernstein_product(const Bernstein& p, const Bernstein& q) {
  const int m = static_cast<int>(p.size()) - 1;
  const int n = static_cast<int>(q.size()) - 1;
  Bernstein r(m + n + 1, 0.0);
  for (int i = 0; i <= m; ++i) {
    const double bi = binomial(m, i);
    for (int j = 0; j <= n; ++j) r[i + j] += bi * binomial(n, j) * p[i] * q[j];
  }
  for (int k = 0; k <= m + n; ++k) r[k] /= binomial(m + n, k);
  return r;
}

Bernstein bernstein_combine(double a, const Bernstein& p, double b, const Bernstein& q) {
  Bernstein r(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) r[i] = a * p[i] + b * q[i];
  return r;
}

std::vector<double> bernstein_roots(const Bernstein& c) {
  RootSearch search;
  if (c.size() > Piece::capacity) throw std::invalid_argument("bernstein_roots: degree above 31");
  Piece whole;
  whole.n = c.size();
  std::copy(c.begin(), c.end(), whole.c);
  // Roots exactly at an end (the avoidance curve's zero curvature at P0 and P5) are divided out,
  // so that isolation does not chase them down to the width limit: p = u q with
  // q_i = p_(i+1) n / (i + 1), and p = (1 - u) q with q_i = p_i n / (n - i).
  const auto all_zero = [&whole] { return std::all_of(whole.c, whole.c + whole.n, [](double v) { return v == 0.0; }); };
  while (whole.n > 1 && whole.front() == 0.0 && !all_zero()) {
    const double n = static_cast<double>(whole.n - 1);
    for (std::size_t i = 0; i + 1 < whole.n; ++i) whole.c[i] = whole.c[i + 1] * n / static_cast<double>(i + 1);
    --whole.n;
  }
  while (whole.n > 1 && whole.back() == 0.0 && !all_zero()) {
    const double n = static_cast<double>(whole.n - 1);
    for (std::size_t i = 0; i + 1 < whole.n; ++i) whole.c[i] = whole.c[i] * n / (n - static_cast<double>(i));
    --whole.n;
  }
  isolate(whole, 0.0, 1.0, search);
  std::vector<double> inside;
  for (double r : search.roots)
    if (r > 0.0 && r < 1.0) inside.push_back(r);
  return inside;
}

}  // namespace riskpath::detail
