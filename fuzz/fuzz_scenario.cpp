// libFuzzer target: the scenario parser on arbitrary bytes. parse_scenario must return a Scenario
// or throw riskpath::Error; any other exception (it escapes and aborts), a crash, a sanitizer
// report or a hang is a bug. A parsed scenario must pass its own validation again and hold no
// non-finite number in its planning problem.

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstdio>
#include <string_view>

#include "fuzz_support.hpp"
#include "riskpath/error.hpp"
#include "riskpath/plan/planner.hpp"
#include "riskpath/io/scenario.hpp"

namespace {

void require(bool ok, const char* what) { fuzz::require(ok, "fuzz_scenario", what); }

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::optional<riskpath::Scenario> parsed = fuzz::parse(data, size);
  if (!parsed) return 0;  // the one documented failure
  const riskpath::Scenario& s = *parsed;
  const riskpath::PlanningProblem& p = s.problem;
  for (double v : {p.risks.front().position.x, p.risks.front().position.y, p.risks.front().peak, p.risks.front().decay, p.vehicle.wheelbase_m,
                   p.vehicle.speed_mps, p.vehicle.radius_m, p.vehicle.max_heading_rad, p.vehicle.max_lateral_accel_mps2})
    require(std::isfinite(v), "a parsed scenario holds a non-finite number");
  try {
    riskpath::validate(p);
    riskpath::validate(s.optimizer);
  } catch (const riskpath::Error&) {
    require(false, "a parsed scenario fails its own validation");
  }
  require(std::isfinite(riskpath::max_curvature(p.vehicle)) && riskpath::max_curvature(p.vehicle) > 0.0,
          "k_max of a parsed vehicle is not a positive finite number");
  return 0;
}
