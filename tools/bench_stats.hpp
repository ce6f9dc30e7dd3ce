#pragma once
// Statistics and helpers shared by `riskpath bench` on one scenario and on a suite (cmd_bench.cpp,
// bench_suite.cpp, bench_chain_suite.cpp).

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "riskpath/error.hpp"

namespace riskpath::cli {

/// The scenario files of a suite: every regular *.yaml in `dir`, in name order; Error where there is none.
inline std::vector<std::filesystem::path> suite_files(const std::string& dir) {
  namespace fs = std::filesystem;
  if (!fs::is_directory(dir)) throw Error(fmt::format("--suite {}: not a directory", dir));
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(dir))
    if (entry.is_regular_file() && entry.path().extension() == ".yaml") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  if (files.empty()) throw Error(fmt::format("--suite {}: no *.yaml scenario files", dir));
  return files;
}

/// Wall time since `start`, ms.
inline double ms_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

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

/// A gap for a progress line: "0.0912%", 3 significant digits; "-" for null (no feasible run).
inline std::string gap_text(const nlohmann::json& gap) {
  return gap.is_number() ? fmt::format("{:.3g}%", gap.get<double>()) : std::string("-");
}

/// `bench`'s progress line for one planner's row (bench_planner in cmd_bench.cpp): "fast: 30/30
/// feasible, median 1103 evaluations, time median 5.819 ms (min 1.897, p95 9.349, max 9.741),
/// gap median 3.42e-05%, worst 4.61e-05%".
inline std::string planner_progress(const nlohmann::json& row) {
  const nlohmann::json& t = row.at("time_ms");
  return fmt::format("{}: {}/{} feasible, median {:.0f} evaluations, time median {:.4g} ms (min {:.4g}, p95 {:.4g}, "
                     "max {:.4g}), gap median {}, worst {}",
                     row.at("algorithm").get<std::string>(), row.at("feasible_runs").get<int>(), row.at("runs").get<int>(),
                     row.at("median_evaluations").get<double>(), t.at("median").get<double>(), t.at("min").get<double>(),
                     t.at("p95").get<double>(), t.at("max").get<double>(), gap_text(row.at("median_gap_percent")),
                     gap_text(row.at("worst_gap_percent")));
}

/// `bench`'s progress line for one pagmo optimiser's row (bench_pagmo): "pagmo cmaes: reached the
/// default planner's median gap (3.42e-05%) at 4000 evaluations: median gap 9.84e-06%, 12.13 ms",
/// or "pagmo pso: did not reach ... within 512000 evaluations: median gap 0.000108% there, 1004 ms".
inline std::string pagmo_progress(const nlohmann::json& row, double target_percent) {
  const std::string name = row.at("algorithm").get<std::string>();
  if (!row.contains("budget")) return fmt::format("pagmo {}: no budget of the ladder covers one generation", name);
  const bool reached = row.at("reached").get<bool>();
  return fmt::format("pagmo {}: {} the default planner's median gap ({:.3g}%) {} {} evaluations: median gap {}{}, "
                     "{:.4g} ms",
                     name, reached ? "reached" : "did not reach", target_percent, reached ? "at" : "within",
                     row.at("budget").get<std::int64_t>(), gap_text(row.at("median_gap_percent")), reached ? "" : " there",
                     row.at("median_time_ms").get<double>());
}

}  // namespace riskpath::cli
