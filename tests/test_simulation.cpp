// The closed loop of paper Figure 2 (simulation.hpp): the bicycle model, the pure-pursuit tracker,
// detection and replanning, the emergency stop, the paper's cases driven end to end, the scenario
// keys and the `riskpath simulate` command.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <numbers>
#include <string>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "output_checks.hpp"
#include "scenario_text.hpp"
#include "riskpath/sim/bicycle.hpp"
#include "riskpath/error.hpp"
#include "riskpath/io/scenario.hpp"
#include "riskpath/sim/simulation.hpp"
#include "riskpath/sim/tracker.hpp"

namespace riskpath {
namespace {

namespace fs = std::filesystem;

constexpr double pi = std::numbers::pi;

Scenario example(const std::string& name) { return load_scenario(fs::path(RISKPATH_SOURCE_DIR) / "examples" / name); }

/// Scenario 1's risk and the paper's vehicle (g = 10), with extra YAML appended, as text.
std::string scenario_1_text(const std::string& extra) {
  return fmt::format(R"(
start: [0, 0]
risks: [{{position: [10, 0], peak: 1, decay: 0.02}}]
vehicle: {{wheelbase_m: 3, max_lateral_accel_g: 0.4, gravity_mps2: 10, speed_mps: 4, radius_m: 2.7}}
{}
)", extra);
}

Scenario scenario_1_with(const std::string& extra) { return parse_scenario(scenario_1_text(extra)); }

// ------------------------------------------------------------------------------- bicycle model

TEST(Bicycle, ConstantSteeringDrivesTheCircleOfRadiusLOverTanDelta) {
  const BicycleLimits limits{3.0, 0.6, 10.0};
  const double delta = 0.4;
  const double radius = 3.0 / std::tan(delta);
  BicycleState state{{0.0, 0.0}, 0.0, 4.0, delta};
  const double dt = 0.01;
  for (int k = 1; k <= 1000; ++k) {
    state = step(state, limits, delta, 0.0, dt);
    const double s = 4.0 * dt * k;
    ASSERT_NEAR(state.position.x, radius * std::sin(s / radius), 1e-9) << k;
    ASSERT_NEAR(state.position.y, radius * (1.0 - std::cos(s / radius)), 1e-9) << k;
    ASSERT_NEAR(state.heading, s / radius, 1e-12) << k;
  }
  // Right turn, a different step: the same circle mirrored.
  BicycleState right{{0.0, 0.0}, 0.0, 2.0, -delta};
  for (int k = 0; k < 77; ++k) right = step(right, limits, -delta, 0.0, 0.013);
  const double s = 2.0 * 0.013 * 77;
  EXPECT_NEAR(right.position.x, radius * std::sin(s / radius), 1e-9);
  EXPECT_NEAR(right.position.y, -radius * (1.0 - std::cos(s / radius)), 1e-9);
}

TEST(Bicycle, SteeringRateAndAngleLimitsAndBraking) {
  const BicycleLimits limits{3.0, 0.5, 1.0};
  BicycleState state{{0.0, 0.0}, 0.0, 0.0, 0.0};
  for (int k = 0; k < 10; ++k) state = step(state, limits, 2.0, 0.0, 0.01);
  EXPECT_NEAR(state.steer, 0.1, 1e-12);  // 1 rad/s for 0.1 s
  for (int k = 0; k < 100; ++k) state = step(state, limits, 2.0, 0.0, 0.01);
  EXPECT_DOUBLE_EQ(state.steer, 0.5);    // held at the angle limit
  EXPECT_DOUBLE_EQ(state.position.x, 0.0);  // standing still

  BicycleState moving{{0.0, 0.0}, 0.0, 4.0, 0.0};
  for (int k = 0; k < 200; ++k) moving = step(moving, limits, 0.0, -5.0, 0.01);
  EXPECT_EQ(moving.speed, 0.0);
  EXPECT_NEAR(moving.position.x, 4.0 * 4.0 / (2.0 * 5.0), 1e-12);  // v^2 / 2b, never reversing
  EXPECT_THROW(validate(BicycleLimits{3.0, 0.5, 0.0}), Error);
}

// ------------------------------------------------------------------------------------- tracker

TEST(PurePursuit, CrossTrackErrorOnAStraightLineDecays) {
  const BicycleLimits limits{3.0, pi / 4, pi / 2};
  PurePursuitTracker tracker(Route({{-10.0, 0.0}, {200.0, 0.0}}), PurePursuitParams{}, limits.wheelbase_m, {0.0, 1.0});
  BicycleState state{{0.0, 1.0}, 0.0, 4.0, 0.0};
  double peak_late = 0.0;
  for (int k = 0; k <= 1000; ++k) {
    const PurePursuitTracker::Command command = tracker.update(state);
    if (k == 0) EXPECT_NEAR(command.projection.cross_track, 1.0, 1e-12);
    if (k == 200) EXPECT_LT(std::abs(command.projection.cross_track), 0.2);  // after 2 s
    if (k >= 500) peak_late = std::max(peak_late, std::abs(command.projection.cross_track));
    state = step(state, limits, command.steer, 0.0, 0.01);
  }
  EXPECT_LT(peak_late, 1e-3);  // after 5 s
  EXPECT_NEAR(state.heading, 0.0, 1e-3);
}

TEST(PurePursuit, FollowsACircleWithoutError) {
  const double radius = 10.0;
  std::vector<Vec2> points;
  for (int i = 0; i <= 3000; ++i) {
    const double a = i * 1e-3;
    points.push_back({radius * std::sin(a), radius * (1.0 - std::cos(a))});
  }
  const BicycleLimits limits{3.0, pi / 4, pi / 2};
  const double delta = std::atan(3.0 / radius);
  PurePursuitTracker tracker(Route(points), PurePursuitParams{}, 3.0, {0.0, 0.0});
  BicycleState state{{0.0, 0.0}, 0.0, 4.0, delta};
  for (int k = 0; k < 500; ++k) {
    const PurePursuitTracker::Command command = tracker.update(state);
    ASSERT_LT(std::abs(command.projection.cross_track), 1e-3) << k;
    state = step(state, limits, command.steer, 0.0, 0.01);
  }
}

// ------------------------------------------------------------------------------ the paper's cases

struct PaperCase {
  const char* file;
  CurvatureModel model;
};

void PrintTo(const PaperCase& c, std::ostream* os) { *os << c.file << " " << to_string(c.model); }

class PaperLoop : public ::testing::TestWithParam<PaperCase> {};

TEST_P(PaperLoop, CircleClearAndRejoined) {
  Scenario scenario = example(GetParam().file);
  scenario.problem.vehicle.curvature_model = GetParam().model;
  const SimulationResult r = simulate(simulation_setup(scenario));
  const SimulationSummary& s = r.summary;
  ASSERT_EQ(r.plans.size(), 1u);
  EXPECT_EQ(r.plans[0].action, ReplanAction::planned);
  // Detected at the scenario's start (the default range is the distance to the risk).
  EXPECT_NEAR(r.plans[0].x_start, 0.0, 1e-9);
  ASSERT_TRUE(s.detection_t_s);
  EXPECT_NEAR(*s.detection_t_s, scenario.simulation.start_before_m / scenario.problem.vehicle.speed_mps, 1e-9);

  EXPECT_TRUE(s.clear) << "min distance " << s.min_distance_m;
  EXPECT_GT(s.min_distance_m, scenario.problem.vehicle.radius_m);
  EXPECT_TRUE(s.rejoined);
  EXPECT_EQ(s.outcome, Outcome::rejoined);
  ASSERT_TRUE(s.settled_after_m);
  EXPECT_LT(*s.settled_after_m, 2.0);
  EXPECT_LT(std::abs(r.trace.back().state.position.y), scenario.simulation.rejoin_tolerance_m);
  EXPECT_LE(s.max_steer_rad, scenario.problem.vehicle.max_steer_rad);
  EXPECT_LE(s.max_steer_rate_rad_s, scenario.simulation.max_steer_rate_rad_s * (1 + 1e-9));
  EXPECT_LT(s.max_cross_track_m, 0.3);

  const double limit = scenario.problem.vehicle.max_lateral_accel_mps2;
  if (GetParam().model == CurvatureModel::lateral_accel) {
    EXPECT_TRUE(s.within_lateral_accel_limit) << s.max_lateral_accel_mps2 << " > " << limit;
    EXPECT_NEAR(s.planner_lateral_accel_limit_mps2, limit, 1e-9);
  } else {
    // docs/model.md §3.2: the paper's k_max lets the planned path ask for more than a_y,max.
    EXPECT_GT(s.planner_lateral_accel_limit_mps2, 1.2 * limit);
    EXPECT_GT(s.planned_max_lateral_accel_mps2, limit);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Paper, PaperLoop,
    ::testing::Values(PaperCase{"paper-scenario-1.yaml", CurvatureModel::paper},
                      PaperCase{"paper-scenario-1.yaml", CurvatureModel::lateral_accel},
                      PaperCase{"paper-scenario-2.yaml", CurvatureModel::paper},
                      PaperCase{"paper-scenario-2.yaml", CurvatureModel::lateral_accel},
                      PaperCase{"test-vehicle.yaml", CurvatureModel::paper},
                      PaperCase{"test-vehicle.yaml", CurvatureModel::lateral_accel}),
    [](const auto& info) {
      std::string name = fs::path(info.param.file).stem().string() + "_" + to_string(info.param.model);
      for (char& c : name)
        if (c == '-') c = '_';
      return name;
    });

TEST(Loop, PathsWithinTheActuatorsSteeringRateAreTrackedWithinFiveCentimetres) {
  // Regression (issue #15): scenario 1's optimal path asks for ~1e5 deg/s at its start; the
  // simulated 90 deg/s actuator lags and cuts in by 0.17 m (lookahead 2 m), and with a 1 m
  // lookahead it oscillates into the risk. Planned within 90 deg/s, the vehicle follows it within
  // 0.07 m at 2 m and within 0.015 m at 1 m (measured).
  const std::string limited = "vehicle: {wheelbase_m: 3, max_lateral_accel_g: 0.4, gravity_mps2: 10, speed_mps: 4, "
                              "radius_m: 2.7, max_steer_rate_deg_s: 90}\n";
  std::string text = scenario_1_text("simulation: {lookahead_m: 1}");
  const SimulationResult free = simulate(simulation_setup(parse_scenario(text)));
  EXPECT_EQ(free.summary.outcome, Outcome::collision);
  const std::string plain = "vehicle: {wheelbase_m: 3, max_lateral_accel_g: 0.4, gravity_mps2: 10, speed_mps: 4, radius_m: 2.7}\n";
  text.replace(text.find(plain), plain.size(), limited);
  const SimulationResult r = simulate(simulation_setup(parse_scenario(text)));
  EXPECT_EQ(r.summary.outcome, Outcome::rejoined);
  EXPECT_LE(r.summary.max_cross_track_m, 0.05);
  EXPECT_LE(r.summary.max_steer_rate_rad_s, 90 * pi / 180 * (1 + 1e-9));
}

// --------------------------------------------------------------------------------- replanning

TEST(Loop, MovingRiskReplansTwiceOnTheGlobalPathAndOnceFromTheCurve) {
  const SimulationResult r = simulate(simulation_setup(example("simulate-moving-risk.yaml")));
  ASSERT_EQ(r.plans.size(), 3u);
  EXPECT_EQ(r.plans[0].trigger, ReplanTrigger::detection);
  EXPECT_EQ(r.plans[0].action, ReplanAction::planned);
  EXPECT_EQ(r.plans[1].trigger, ReplanTrigger::update);
  EXPECT_TRUE(r.plans[1].on_global_path);
  EXPECT_EQ(r.plans[1].action, ReplanAction::planned);
  EXPECT_NEAR(r.plans[1].x_start, r.plans[1].state.position.x, 1e-12);  // starts where the vehicle is
  EXPECT_EQ(r.plans[1].start.offset_m, r.plans[1].state.position.y);
  // At 2.5 s, 0.78 m off the global path and heading -18.3 deg: the paper's family has no path
  // within 90 deg/s of steering from there (its Q2 mirrors a Q1 that begins at the vehicle, too
  // short a return), and the knot chain has one (from off the global path its exit may run as far
  // as a return within the limits needs, past the 7 m left to the risk): planned from the curve.
  EXPECT_FALSE(r.plans[2].on_global_path);
  ASSERT_TRUE(r.plans[2].plan);
  EXPECT_EQ(r.plans[2].plan->status, PlanStatus::infeasible);
  ASSERT_TRUE(r.plans[2].chain);
  EXPECT_EQ(r.plans[2].chain->status, PlanStatus::planned);
  EXPECT_EQ(r.plans[2].action, ReplanAction::planned);
  EXPECT_EQ(r.summary.plans_made, 4);
  EXPECT_EQ(r.summary.outcome, Outcome::rejoined);
  EXPECT_TRUE(r.summary.clear);
  EXPECT_TRUE(r.summary.within_lateral_accel_limit);
  // The vehicle ends back on the global path; the noise (seeded) moved each estimate.
  EXPECT_EQ(r.trace.back().plan, -1);
  EXPECT_NE(r.plans[2].estimate.x, 12.0);
}

TEST(Loop, AnEstimateThatMovesOnTheCurveIsReplannedFromTheVehiclesState) {
  // Regression (issue #15): off the global path the loop could only keep the route or brake.
  const SimulationResult r = simulate(simulation_setup(example("simulate-replan-on-curve.yaml")));
  ASSERT_EQ(r.plans.size(), 2u);
  const ReplanRecord& replan = r.plans[1];
  EXPECT_FALSE(replan.on_global_path);
  EXPECT_EQ(replan.action, ReplanAction::planned);
  EXPECT_LT(replan.start.offset_m, -0.2);  // on the first curve, right of the global path
  EXPECT_EQ(replan.start.offset_m, replan.state.position.y);
  EXPECT_NEAR(replan.start.heading_rad, replan.state.heading, 1e-12);
  EXPECT_NEAR(replan.start.curvature, std::tan(replan.state.steer) / 3.0, 1e-12);
  EXPECT_EQ(r.summary.outcome, Outcome::rejoined);
  EXPECT_TRUE(r.summary.clear);
  EXPECT_LE(r.summary.max_cross_track_m, 0.1);
  // The new path starts at the vehicle: P0 at its position, with its heading.
  const AvoidancePath path(PathAnchor{0.0, replan.estimate.x - replan.x_start, replan.start}, replan.plan->params);
  EXPECT_NEAR(path.first().point(0.0).y, replan.state.position.y, 1e-12);
  EXPECT_NEAR(path.first().heading(0.0), replan.state.heading, 1e-12);
}

TEST(Loop, SeveralRisksOnABendArePlannedPastFromTheVehiclesStateAsTheSensorReachesThem) {
  // Three risks (one with a keep-out radius of its own) on a road that bends, a sensor of 22 m:
  // each appears while the vehicle is avoiding the one before, and the fire's estimate moves at
  // t = 5 s. Every decision is a plan past every estimate ahead, from the vehicle's state.
  const Scenario scenario = example("simulate-bend-several-risks.yaml");
  const SimulationResult r = simulate(simulation_setup(scenario));
  ASSERT_EQ(r.plans.size(), 4u);
  int off_path = 0;
  for (std::size_t i = 0; i < r.plans.size(); ++i) {
    const ReplanRecord& p = r.plans[i];
    EXPECT_EQ(p.action, ReplanAction::planned) << i << ": " << p.reason;
    ASSERT_TRUE(p.chain) << i;  // a road that bends: the knot chain
    ASSERT_FALSE(p.path.empty()) << i;
    EXPECT_LT(distance(p.path.front(), p.state.position), 1e-6) << i;  // it starts where the vehicle is
    off_path += !p.on_global_path;
  }
  // Past every risk seen so far whose estimate lies ahead: the mine; the mine and the fire; at
  // t = 5 s (the mine behind) the fire; the fire and the second mine.
  const std::size_t planned_past[] = {1, 2, 1, 2};
  for (std::size_t i = 0; i < r.plans.size(); ++i) {
    EXPECT_EQ(r.plans[i].estimates_planned.size(), planned_past[i]) << i;
    for (Vec2 e : r.plans[i].estimates_planned)  // ahead of the vehicle along the road
      EXPECT_GT(scenario.problem.road->project(e).x, scenario.problem.road->project(r.plans[i].state.position).x) << i;
  }
  EXPECT_GE(off_path, 3);
  EXPECT_EQ(r.plans[2].trigger, ReplanTrigger::update);
  EXPECT_EQ(r.plans[2].risk, 1u);
  EXPECT_EQ(r.summary.outcome, Outcome::rejoined);
  EXPECT_LE(r.summary.max_cross_track_m, 0.1);
  // Clear of every keep-out circle, the fire's its own 3.2 m, recomputed from the trace.
  for (const RiskPoint& risk : scenario.problem.risks) {
    double closest = INFINITY;
    for (const TraceSample& a : r.trace) closest = std::min(closest, distance(a.state.position, risk.position));
    EXPECT_GT(closest, keep_out_m(risk, scenario.problem.vehicle));
  }
  EXPECT_TRUE(r.summary.clear);
  EXPECT_LE(r.summary.min_distance_m - r.summary.closest_keep_out_m, 0.5);  // the tightest pass
  // Back on the road: offset and heading from it within the rejoin tolerances at the end.
  EXPECT_LE(std::abs(r.trace.back().offset_m), scenario.simulation.rejoin_tolerance_m);
  EXPECT_NEAR(distance(r.trace.back().state.position,
                       scenario.problem.road->to_cartesian(r.trace.back().station_m, r.trace.back().offset_m)), 0.0, 1e-6);
}

TEST(Loop, ARiskWithAKeepOutRadiusOfItsOwnIsPlannedByTheChain) {
  // Regression: the loop gave every plan to the paper's planner, which keeps R_V from its one
  // risk; a risk with its own radius_m was "not plannable" and the vehicle braked.
  const Scenario scenario = parse_scenario(R"(
start: [0, 0]
risks: [{position: [12, 0], peak: 1, decay: 0.02, radius_m: 3.2}]
vehicle: {wheelbase_m: 3, max_lateral_accel_g: 0.4, gravity_mps2: 10, speed_mps: 4, radius_m: 2.7}
)");
  const SimulationResult r = simulate(simulation_setup(scenario));
  ASSERT_FALSE(r.plans.empty());
  EXPECT_EQ(r.plans[0].action, ReplanAction::planned) << r.plans[0].reason;
  EXPECT_TRUE(r.plans[0].chain);
  EXPECT_EQ(r.summary.outcome, Outcome::rejoined);
  EXPECT_GT(r.summary.min_distance_m, 3.2);
  EXPECT_EQ(r.summary.closest_keep_out_m, 3.2);
}

TEST(Loop, ASteepHeadingOnTheCurveIsReplannedByTheChainWhereThePapersFamilyHasNone) {
  // At 10 m/s (k_max 0.039 1/m) the estimate moves at t = 1.6 s onto the first curve ahead, 13 m
  // on, while the vehicle heads 25.6 deg right: the paper's path, parallel to the global path at
  // the risk's abscissa, cannot turn back by then. Before, the loop braked to a stop; the chain,
  // its first knot past the turn (docs/model.md §12), passes the risk and rejoins.
  const Scenario scenario = parse_scenario(R"(
start: [0, 0]
risks: [{position: [24, -11.5], peak: 1, decay: 0.02}]
vehicle: {wheelbase_m: 3, max_lateral_accel_g: 0.4, speed_mps: 10, radius_m: 2.7, max_steer_rate_deg_s: 90}
sensor: {range_m: 40}
risk_updates: [{t_s: 0.0, position: [40, 0.5]}, {t_s: 1.6, position: [24, -11.5]}]
)");
  const SimulationResult r = simulate(simulation_setup(scenario));
  ASSERT_EQ(r.plans.size(), 2u);
  const ReplanRecord& replan = r.plans[1];
  EXPECT_FALSE(replan.on_global_path);
  EXPECT_LT(replan.start.heading_rad, -0.4);
  ASSERT_TRUE(replan.plan);
  EXPECT_EQ(replan.plan->status, PlanStatus::infeasible);
  ASSERT_TRUE(replan.chain);
  EXPECT_EQ(replan.chain->status, PlanStatus::planned);
  EXPECT_EQ(replan.action, ReplanAction::planned);
  EXPECT_EQ(r.summary.outcome, Outcome::rejoined);
  EXPECT_GT(r.summary.min_distance_m, 2.7);
  EXPECT_LE(r.summary.max_cross_track_m, 0.1);
}

TEST(Loop, SameSeedSameRunOtherSeedOtherEstimates) {
  const Scenario scenario = example("simulate-moving-risk.yaml");
  const SimulationResult a = simulate(simulation_setup(scenario));
  const SimulationResult b = simulate(simulation_setup(scenario));
  ASSERT_EQ(a.trace.size(), b.trace.size());
  for (std::size_t i = 0; i < a.trace.size(); ++i) {
    ASSERT_EQ(a.trace[i].state.position.x, b.trace[i].state.position.x);
    ASSERT_EQ(a.trace[i].state.position.y, b.trace[i].state.position.y);
  }
  Scenario other = scenario;
  other.sensor.seed = 4;
  EXPECT_NE(simulate(simulation_setup(other)).plans[0].estimate.x, a.plans[0].estimate.x);
}

TEST(Loop, AnEstimateOnTheCurveAheadStopsTheVehicle) {
  // Where the vehicle would be 1 s after the detection on scenario 1's path...
  const SimulationResult free_run = simulate(simulation_setup(scenario_1_with("")));
  const TraceSample& ahead = free_run.trace.at(static_cast<std::size_t>(std::lround(2.25 / 0.01)));
  // ...is where the risk is reported 0.25 s after the detection: off the global path now, and the
  // curve runs through the estimate.
  const SimulationResult r = simulate(simulation_setup(scenario_1_with(fmt::format(
      "risk_updates: [{{t_s: 1.5, position: [{}, {}]}}]", ahead.state.position.x, ahead.state.position.y))));
  ASSERT_EQ(r.plans.size(), 2u);
  EXPECT_FALSE(r.plans[1].on_global_path);
  EXPECT_EQ(r.plans[1].action, ReplanAction::stop);
  ASSERT_TRUE(r.plans[1].plan);  // it brakes only once no path from the vehicle's state clears the estimate
  EXPECT_EQ(r.plans[1].plan->status, PlanStatus::infeasible);
  EXPECT_NE(r.plans[1].reason.find("emergency stop"), std::string::npos) << r.plans[1].reason;
  EXPECT_TRUE(r.trace.back().braking);
  EXPECT_EQ(r.trace.back().state.speed, 0.0);
  EXPECT_EQ(r.summary.outcome, r.summary.clear ? Outcome::stopped : Outcome::collision);
}

TEST(Loop, TooLateToAvoidStopsOrReportsTheCollision) {
  // Detected 6 m away: no feasible path, the vehicle brakes and stops clear of the risk.
  const SimulationResult stopped = simulate(simulation_setup(scenario_1_with("sensor: {range_m: 6}")));
  ASSERT_EQ(stopped.plans.size(), 1u);
  EXPECT_EQ(stopped.plans[0].action, ReplanAction::stop);
  ASSERT_TRUE(stopped.plans[0].plan);
  EXPECT_EQ(stopped.plans[0].plan->status, PlanStatus::infeasible);
  EXPECT_EQ(stopped.summary.outcome, Outcome::stopped);
  EXPECT_TRUE(stopped.summary.clear);
  EXPECT_EQ(stopped.trace.back().state.speed, 0.0);

  // Detected 3.5 m away: too close to plan, and too close to stop; the collision is reported.
  const SimulationResult hit = simulate(simulation_setup(scenario_1_with("sensor: {range_m: 3.5}")));
  ASSERT_EQ(hit.plans.size(), 1u);
  EXPECT_EQ(hit.plans[0].action, ReplanAction::stop);
  EXPECT_FALSE(hit.plans[0].plan);
  EXPECT_NE(hit.plans[0].reason.find("too close to avoid"), std::string::npos) << hit.plans[0].reason;
  EXPECT_FALSE(hit.summary.clear);
  EXPECT_EQ(hit.summary.outcome, Outcome::collision);
  EXPECT_LE(hit.summary.min_distance_m, 2.7);
}

TEST(Loop, LatencyDelaysThePlanWhileTheVehicleDrivesOn) {
  const SimulationResult r = simulate(simulation_setup(scenario_1_with("sensor: {range_m: 12}\nsimulation: {planning_latency_s: 0.25}")));
  ASSERT_EQ(r.plans.size(), 1u);
  const ReplanRecord& p = r.plans[0];
  ASSERT_TRUE(r.summary.detection_t_s);
  EXPECT_NEAR(p.t_s - p.requested_t_s, 0.25, 1e-9);
  EXPECT_NEAR(p.requested_t_s, *r.summary.detection_t_s, 1e-12);
  EXPECT_NEAR(p.x_start, -2.0 + 4.0 * 0.25, 0.05);  // detected 12 m away, then 1 m further on
  EXPECT_EQ(r.summary.outcome, Outcome::rejoined);
  EXPECT_GT(p.plan->runtime_ms, 0.0);  // measured, recorded, never used for the timing
}

// ------------------------------------------------------------------------------- scenario keys

TEST(SimulationKeys, DefaultsWithoutTheSections) {
  const Scenario s = example("paper-scenario-1.yaml");
  EXPECT_FALSE(s.sensor.range_m);
  EXPECT_EQ(s.sensor.noise_m, 0.0);
  EXPECT_TRUE(s.risk_updates.empty());
  EXPECT_EQ(s.simulation.dt_s, SimulationSettings{}.dt_s);
  EXPECT_EQ(s.simulation.tracker, TrackerKind::pure_pursuit);
}

TEST(SimulationKeys, ParsedInSIUnits) {
  const Scenario s = scenario_1_with(R"(
sensor: {range_m: 9, noise_m: 0.1, seed: 7}
risk_updates: [{t_s: 1, position: [10.5, 0.4]}, {t_s: 2, position: [10, 0]}]
simulation: {dt_s: 0.02, duration_s: 30, start_before_m: 3, tracker: pure_pursuit, lookahead_m: 2.5,
             max_steer_rate_deg_s: 60, planning_latency_s: 0.1, clearance_margin_m: 0.2,
             replan_offset_m: 0.05, replan_heading_deg: 2, rejoin_tolerance_m: 0.2, rejoin_heading_deg: 3,
             brake_decel_mps2: 6, run_out_m: 5})");
  EXPECT_EQ(*s.sensor.range_m, 9.0);
  EXPECT_EQ(s.sensor.seed, 7u);
  ASSERT_EQ(s.risk_updates.size(), 2u);
  EXPECT_EQ(s.risk_updates[0].position.x, 10.5);
  EXPECT_EQ(s.simulation.pure_pursuit.lookahead_m, 2.5);
  EXPECT_NEAR(s.simulation.max_steer_rate_rad_s, pi / 3, 1e-15);
  EXPECT_NEAR(s.simulation.replan_heading_rad, 2 * pi / 180, 1e-15);
  EXPECT_EQ(s.simulation.run_out_m, 5.0);
}

TEST(SimulationKeys, GeodeticUpdatesInThePathFrame) {
  Scenario s = example("test-vehicle.yaml");
  const std::string text = R"(
frame: geodetic
start: {lon_deg: 108.2689, lat_deg: 34.5297}
heading_deg: 0
risks: [{position: {lon_deg: 108.2689, lat_deg: 34.5298}, peak: 1, decay: 0.03}]
vehicle: {wheelbase_m: 3.466, max_lateral_accel_g: 0.4, speed_mps: 4, radius_m: 2.41}
risk_updates: [{t_s: 1, position: {lon_deg: 108.2689, lat_deg: 34.5298}}]
)";
  s = parse_scenario(text);
  ASSERT_EQ(s.risk_updates.size(), 1u);
  EXPECT_NEAR(s.risk_updates[0].position.x, s.problem.risks.front().position.x, 1e-9);
  EXPECT_NEAR(s.risk_updates[0].position.y, 0.0, 1e-9);
}

void expect_error(const std::string& extra, const std::string& message) {
  testing::expect_parse_error(scenario_1_text(extra), message);
}

TEST(SimulationKeys, StrictErrorsNameTheKey) {
  expect_error("simulation: {lookahed_m: 2}", "simulation.lookahed_m: unknown key; did you mean 'lookahead_m'?");
  expect_error("sensor: {range_m: 0}", "sensor.range_m = 0: must be > 0");
  expect_error("sensor: {noise_m: -1}", "sensor.noise_m = -1: must be >= 0");
  expect_error("simulation: {dt_s: 2}", "simulation.dt_s = 2: must be <= 1");
  expect_error("simulation: {tracker: stanley}", "simulation.tracker: 'stanley' is not one of pure_pursuit");
  expect_error("simulation: {max_steer_rate_deg_s: -5}", "simulation.max_steer_rate_deg_s = -5: must be > 0");
  expect_error("risk_updates: [{t_s: 2, position: [1, 1]}, {t_s: 1, position: [1, 1]}]",
               "risk_updates[1].t_s = 1: must be >= the previous update's 2");
  expect_error("risk_updates: [{t_s: 1}]", "risk_updates[0].position: missing required key");
  expect_error("risk_updates: {t_s: 1}", "risk_updates: expected a list");
  expect_error("risk_updates: [{t_s: 1, position: [1, 1], risk: 1}]",
               "risk_updates[0].risk = 1: must name one of the 1 risks (0 to 0)");
}

// ------------------------------------------------------------------------------ the command

TEST(SimulateCommand, WritesTheTraceJsonAndCsv) {
  const fs::path dir = testing::fresh_temp_dir("simulate");
  const std::string command =
      fmt::format("'{}' simulate '{}/examples/paper-scenario-2.yaml' --out '{}' --csv '{}' -q 2>'{}'", RISKPATH_CLI,
                  RISKPATH_SOURCE_DIR, (dir / "trace.json").string(), (dir / "trace.csv").string(),
                  (dir / "stderr").string());
  ASSERT_EQ(std::system(command.c_str()), 0) << testing::read_text(dir / "stderr");
  EXPECT_EQ(testing::read_text(dir / "stderr"), "");
  const nlohmann::json out = nlohmann::json::parse(testing::read_text(dir / "trace.json"));
  EXPECT_EQ(out.at("summary").at("outcome"), "rejoined");
  EXPECT_TRUE(out.at("summary").at("clear").get<bool>());
  EXPECT_EQ(out.at("plans").size(), 1u);
  EXPECT_EQ(out.at("plans")[0].at("status"), "ok");
  EXPECT_EQ(out.at("plans")[0].at("control_points").size(), 11u);
  EXPECT_GT(out.at("plans")[0].at("runtime_ms").get<double>(), 0.0);
  const nlohmann::json& row = out.at("trace").at(0);
  for (const char* key : {"t_s", "x", "y", "heading_deg", "speed_mps", "steer_deg", "distance_m", "cross_track_m",
                          "lateral_accel_mps2", "path", "plan", "braking"})
    EXPECT_TRUE(row.contains(key)) << key;
  const std::string csv = testing::read_text(dir / "trace.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "t_s,x,y,heading_deg,speed_mps,steer_deg,s_m,d_m,distance_m,cross_track_m,lateral_accel_mps2,path,plan,braking");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), static_cast<long>(out.at("trace").size()) + 1);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace riskpath
