#pragma once
// Statistics shared by `riskpath bench` on one scenario and on a suite (cmd_bench.cpp, bench_suite.cpp).

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace riskpath::cli {

/// The q-quantile (q in [0, 1]) of `v` (not empty), interpolated linearly between order
/// statistics; +inf entries (runs that found no path) sort last and make the quantiles that
/// reach them infinite.
inline double percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  const double at = q * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(at));
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  const double share = at - static_cast<double>(lo);
  if (share == 0.0 || v[hi] == v[lo]) return v[lo];
  if (std::isinf(v[hi])) return v[hi];
  return v[lo] + share * (v[hi] - v[lo]);
}

/// How far `risk` lies above `best`, percent of `best`.
inline double gap_percent(double risk, double best) { return 100.0 * (risk / best - 1.0); }

}  // namespace riskpath::cli
