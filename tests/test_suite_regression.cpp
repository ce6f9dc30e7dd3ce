// The scenario suite's regression subset (issue #12, docs/suite.md): every 5th file of bench/suite
// in name order (the 1st, 6th, 11th, ...), seeds 1..3, with the default planner and the scenario's
// own settings. A scenario feasible per bench/suite/best_known.json must be planned on every seed
// (no false infeasible) within 1% of its best-known risk; one proven infeasible must not be planned
// (one infeasible without proof may yet have a path, so it asserts nothing).

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "riskpath/plan/planner.hpp"
#include "riskpath/io/scenario.hpp"

namespace riskpath {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr std::size_t subset_stride = 5;
constexpr int seeds = 3;
constexpr double max_gap_percent = 1.0;

fs::path suite_dir() { return fs::path(RISKPATH_SOURCE_DIR) / "bench" / "suite"; }

/// The subset: every `subset_stride`-th suite file in name order, starting with the first.
std::vector<std::string> subset() {
  std::vector<std::string> names;
  if (fs::is_directory(suite_dir()))
    for (const auto& entry : fs::directory_iterator(suite_dir()))
      if (entry.path().extension() == ".yaml") names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  std::vector<std::string> out;
  for (std::size_t i = 0; i < names.size(); i += subset_stride) out.push_back(names[i]);
  return out;
}

const json& best_known() {
  static const json known = [] {
    std::ifstream in(suite_dir() / "best_known.json");
    return in ? json::parse(in).value("scenarios", json::object()) : json::object();
  }();
  return known;
}

TEST(SuiteRegression, SubsetCoversAtLeast60ScenariosWithBestKnownValues) {
  const std::vector<std::string> names = subset();
  EXPECT_GE(names.size(), 60u);
  for (const std::string& name : names) EXPECT_TRUE(best_known().contains(name)) << name << " has no best-known entry";
}

class SuiteScenario : public ::testing::TestWithParam<std::string> {};

TEST_P(SuiteScenario, NoFalseInfeasibleAndGapWithinOnePercent) {
  const std::string& name = GetParam();
  ASSERT_TRUE(best_known().contains(name)) << name << " has no best-known entry";
  const json& known = best_known()[name];
  const Scenario scenario = load_scenario(suite_dir() / name);
  const bool feasible = known.at("feasible").get<bool>();
  const bool proven = !feasible && known.value("argument", std::string()).rfind("proven", 0) == 0;
  OptimizerSettings settings = scenario.optimizer;
  settings.time_budget_ms = 0.0;
  for (int seed = 1; seed <= seeds; ++seed) {
    settings.iga.seed = static_cast<std::uint64_t>(seed);
    const PlanResult r = plan(scenario.problem, settings);
    if (feasible) {
      const double best = known.at("risk").get<double>();
      ASSERT_EQ(r.status, PlanStatus::planned)
          << name << " seed " << seed << ": false infeasible (best known " << best << "); "
          << (r.reasons.empty() ? "" : r.reasons.front());
      EXPECT_LE(100.0 * (r.evaluation.metrics.risk / best - 1.0), max_gap_percent)
          << name << " seed " << seed << ": risk " << r.evaluation.metrics.risk << ", best known " << best;
    } else if (proven) {
      EXPECT_EQ(r.status, PlanStatus::infeasible) << name << " seed " << seed << ": planned a proven-infeasible scenario";
    }
  }
}

std::string test_name(const ::testing::TestParamInfo<std::string>& info) {
  std::string s = fs::path(info.param).stem().string();
  for (char& c : s)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return s;
}

INSTANTIATE_TEST_SUITE_P(Suite, SuiteScenario, ::testing::ValuesIn(subset()), test_name);

}  // namespace
}  // namespace riskpath
