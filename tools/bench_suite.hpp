#pragma once
// `riskpath bench --suite DIR`: the default planner against the suite's best-known values and
// against pagmo's CMA-ES at equal evaluations and at equal wall time; `--refresh-best-known`
// computes those values (docs/suite.md). Built into riskpath-compare (pagmo).

#include <string>

namespace riskpath::cli {

struct SuiteArgs {
  std::string dir;           ///< the suite: every *.yaml in it, in name order
  std::string best_known;    ///< best-known file; default DIR/best_known.json
  int seeds = 10;            ///< bench: seeds 1..seeds per scenario and solver
  int refresh_seeds = 50;    ///< refresh: default-planner seeds 1..refresh_seeds with a large budget
  unsigned threads = 1;      ///< scenarios run side by side (bench default 1: clean times)
  std::string out;           ///< bench: JSON of every run
  bool refresh = false;      ///< compute and write the best-known file instead of benchmarking
  /// refresh: also the long runs of best_known() where an entry exists (always where none does)
  bool long_runs = false;
  bool quiet = false;
};

int run_bench_suite(const SuiteArgs& args);

/// Whether the suite's scenarios are the chain's (needs_chain: several risks, roads that bend);
/// throws Error where they are of both kinds.
bool is_chain_suite(const std::string& dir);
/// `riskpath bench --suite DIR` on chain scenarios (bench_chain_suite.cpp): plan_chain against the
/// suite's best-known values, overall, by the number of risks and by the road; no CMA-ES (its
/// problem is the paper's five genes). `--refresh-best-known`: plan_chain with a large budget over
/// seeds 1..refresh_seeds, and the previous entry.
int run_bench_chain_suite(const SuiteArgs& args);

}  // namespace riskpath::cli
