#pragma once
// Scenario text shared by the scenario and reliability tests.

#include <string>

#include <gtest/gtest.h>

namespace riskpath::testing {

/// Paper scenario 1 with only the required keys.
inline const std::string minimal_scenario = R"yaml(
start: [0, 0]
risks:
  - position: [10, 0]
    peak: 1.0
    decay: 0.02
vehicle:
  wheelbase_m: 3.0
  max_lateral_accel_g: 0.4
  speed_mps: 4.0
  radius_m: 2.7
)yaml";

/// `text` with the first occurrence of `from` replaced by `to` (which must exist).
inline std::string edit(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "'" << from << "' not in the scenario";
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

}  // namespace riskpath::testing
