// Scenario files: valid local, geodetic and JSON scenarios, defaults, and one error per bad input
// whose message names the offending key.

#include <gtest/gtest.h>

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <initializer_list>
#include <numbers>
#include <optional>
#include <string>

#include "riskpath/error.hpp"
#include "riskpath/io/scenario.hpp"
#include "riskpath/plan/settings.hpp"
#include "scenario_text.hpp"

namespace riskpath {
namespace {

constexpr double deg = std::numbers::pi / 180.0;

const std::filesystem::path data_dir = std::filesystem::path(RISKPATH_SOURCE_DIR) / "tests/data/scenarios";

using testing::edit;
const std::string& minimal = testing::minimal_scenario;

const std::string geodetic_start = "start: {lon_deg: \"108°16'08.02\\\"E\", lat_deg: \"34°31'47.02\\\"N\"}";

/// The paper's real-vehicle test (§7) in the geodetic frame.
const std::string geodetic = R"yaml(
frame: geodetic
start: {lon_deg: "108°16'08.02\"E", lat_deg: "34°31'47.02\"N"}
heading_deg: 0
risks:
  - position: {lon_deg: 108d16m08.02sE, lat_deg: 34d31m47.46sN}
    peak: 1.0
    decay: 0.03
vehicle:
  wheelbase_m: 3.466
  max_lateral_accel_g: 0.4
  gravity_mps2: 10
  speed_mps: 4.0
  radius_m: 2.41
  curvature_model: paper
  max_steer_deg: 50
optimizer: {algorithm: iga, local_radius_m: 0.1, seed: 18446744073709551615}
)yaml";

/// Expects parse_scenario(text, "case.yaml") to throw one line starting with the source and
/// containing each of `parts`.
void expect_error(const std::string& text, std::initializer_list<std::string> parts) {
  try {
    parse_scenario(text, "case.yaml");
    ADD_FAILURE() << "no error for:\n" << text;
  } catch (const Error& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind("case.yaml: ", 0), 0u) << msg;
    EXPECT_EQ(msg.find("case.yaml", 1), std::string::npos) << "source given twice: " << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
    for (const auto& part : parts) EXPECT_NE(msg.find(part), std::string::npos) << "'" << part << "' not in: " << msg;
  }
}

TEST(ScenarioTest, MinimalLocalScenarioGetsDefaults) {
  const Scenario s = parse_scenario(minimal);
  EXPECT_EQ(s.frame, Frame::local);
  EXPECT_EQ(s.source, "<string>");
  EXPECT_FALSE(s.geo.has_value());
  EXPECT_DOUBLE_EQ(s.heading_deg, 0.0);
  EXPECT_DOUBLE_EQ(s.problem.risks.front().position.x, 10.0);
  EXPECT_DOUBLE_EQ(s.problem.risks.front().position.y, 0.0);
  EXPECT_DOUBLE_EQ(s.problem.risks.front().peak, 1.0);
  EXPECT_DOUBLE_EQ(s.problem.risks.front().decay, 0.02);
  EXPECT_EQ(s.problem.risk_distance, RiskDistance::edge);
  EXPECT_FALSE(s.problem.corridor.has_value());
  const Vehicle& v = s.problem.vehicle;
  EXPECT_DOUBLE_EQ(v.wheelbase_m, 3.0);
  EXPECT_DOUBLE_EQ(v.max_lateral_accel_mps2, 0.4 * standard_gravity_mps2);
  EXPECT_DOUBLE_EQ(v.speed_mps, 4.0);
  EXPECT_DOUBLE_EQ(v.radius_m, 2.7);
  EXPECT_DOUBLE_EQ(v.max_heading_rad, 45 * deg);
  EXPECT_DOUBLE_EQ(v.max_steer_rad, 45 * deg);
  EXPECT_EQ(v.curvature_model, CurvatureModel::lateral_accel);
  EXPECT_FALSE(v.max_curvature.has_value());
  const IgaParams defaults;
  const IgaParams& p = s.optimizer.iga;
  EXPECT_EQ(s.optimizer.algorithm, Algorithm::fast);
  EXPECT_EQ(p.population, defaults.population);
  EXPECT_EQ(p.generations, defaults.generations);
  EXPECT_EQ(p.elite_fraction, defaults.elite_fraction);
  EXPECT_EQ(p.roulette_fraction, defaults.roulette_fraction);
  EXPECT_EQ(p.mutation_rate, defaults.mutation_rate);
  EXPECT_EQ(p.local_radius_m, defaults.local_radius_m);
  EXPECT_EQ(p.stall_generations, defaults.stall_generations);
  EXPECT_EQ(p.improvement_share, defaults.improvement_share);
  EXPECT_EQ(p.dominant_probability, defaults.dominant_probability);
  EXPECT_EQ(p.stop_after_stall, defaults.stop_after_stall);
  EXPECT_EQ(p.seed, defaults.seed);
}

TEST(ScenarioTest, FullLocalScenario) {
  const Scenario s = parse_scenario(R"yaml(
frame: local
start: [5, 5]
heading_deg: 90            # the global path runs along the user's +Y
risks:
  - position: [3, 17]      # 12 m ahead, 2 m to the left (-X_user is +Y_path)
    peak: 2.5
    decay: 0.05
risk_distance: center
corridor: {left_m: 6, right_m: 0}
vehicle:
  wheelbase_m: 2.5
  max_lateral_accel_g: 0.4
  gravity_mps2: 10
  speed_mps: 5
  radius_m: 1.5
  max_heading_deg: 40
  curvature_model: paper
  max_curvature: 0.3
  max_steer_deg: 35
optimizer:
  algorithm: iga
  population: 60
  generations: 50
  elite_fraction: 0.2
  roulette_fraction: 0.3
  mutation_rate: 0.1
  local_radius_m: 0.15
  stall_generations: 10
  improvement_share: 0.3
  dominant_probability: 0.7
  stop_after_stall: 25
  seed: 42
)yaml",
                                    "full.yaml");
  EXPECT_EQ(s.source, "full.yaml");
  EXPECT_DOUBLE_EQ(s.heading_deg, 90.0);
  EXPECT_DOUBLE_EQ(s.plane.origin.x, 5.0);
  EXPECT_DOUBLE_EQ(s.plane.origin.y, 5.0);
  EXPECT_DOUBLE_EQ(s.plane.heading_rad, 90 * deg);
  EXPECT_NEAR(s.problem.risks.front().position.x, 12.0, 1e-12);
  EXPECT_NEAR(s.problem.risks.front().position.y, 2.0, 1e-12);
  EXPECT_DOUBLE_EQ(s.problem.risks.front().peak, 2.5);
  EXPECT_DOUBLE_EQ(s.problem.risks.front().decay, 0.05);
  EXPECT_EQ(s.problem.risk_distance, RiskDistance::center);
  ASSERT_TRUE(s.problem.corridor.has_value());
  EXPECT_DOUBLE_EQ(s.problem.corridor->left_m, 6.0);
  EXPECT_DOUBLE_EQ(s.problem.corridor->right_m, 0.0);
  const Vehicle& v = s.problem.vehicle;
  EXPECT_DOUBLE_EQ(v.wheelbase_m, 2.5);
  EXPECT_DOUBLE_EQ(v.max_lateral_accel_mps2, 4.0);  // 0.4 g with g = 10
  EXPECT_DOUBLE_EQ(v.speed_mps, 5.0);
  EXPECT_DOUBLE_EQ(v.radius_m, 1.5);
  EXPECT_DOUBLE_EQ(v.max_heading_rad, 40 * deg);
  EXPECT_DOUBLE_EQ(v.max_steer_rad, 35 * deg);
  EXPECT_EQ(v.curvature_model, CurvatureModel::paper);
  EXPECT_EQ(v.max_curvature, 0.3);
  const IgaParams& p = s.optimizer.iga;
  EXPECT_EQ(p.population, 60);
  EXPECT_EQ(p.generations, 50);
  EXPECT_DOUBLE_EQ(p.elite_fraction, 0.2);
  EXPECT_DOUBLE_EQ(p.roulette_fraction, 0.3);
  EXPECT_DOUBLE_EQ(p.mutation_rate, 0.1);
  EXPECT_DOUBLE_EQ(p.local_radius_m, 0.15);
  EXPECT_EQ(p.stall_generations, 10);
  EXPECT_DOUBLE_EQ(p.improvement_share, 0.3);
  EXPECT_DOUBLE_EQ(p.dominant_probability, 0.7);
  EXPECT_EQ(p.stop_after_stall, 25);
  EXPECT_EQ(p.seed, 42u);
}

TEST(ScenarioTest, LateralAccelInMps2) {
  const Scenario s = parse_scenario(edit(minimal, "max_lateral_accel_g: 0.4", "max_lateral_accel_mps2: 3.5"));
  EXPECT_DOUBLE_EQ(s.problem.vehicle.max_lateral_accel_mps2, 3.5);
}

TEST(ScenarioTest, SteeringRateLimitInDegreesPerSecond) {
  EXPECT_FALSE(parse_scenario(minimal).problem.vehicle.max_steer_rate_rad_s);  // none by default
  const Scenario s = parse_scenario(edit(minimal, "radius_m: 2.7", "radius_m: 2.7\n  max_steer_rate_deg_s: 90"));
  ASSERT_TRUE(s.problem.vehicle.max_steer_rate_rad_s);
  EXPECT_DOUBLE_EQ(*s.problem.vehicle.max_steer_rate_rad_s, 90 * deg);
}

TEST(ScenarioTest, PlanThreadsDefaultToAllCores) {
  EXPECT_EQ(parse_scenario(minimal).optimizer.threads, 0u);
  const Scenario s = parse_scenario(minimal + "optimizer: {threads: 1}\n");
  EXPECT_EQ(s.optimizer.threads, 1u);
  OptimizerSettings bad = s.optimizer;
  bad.threads = 300;
  try {
    validate(bad);
    FAIL() << "no error for threads 300";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("optimizer.threads = 300"), std::string::npos) << e.what();
  }
}

TEST(ScenarioTest, StartStateInDegreesAndOneOverMetres) {
  EXPECT_TRUE(parse_scenario(minimal).problem.start_state.on_global_path());
  const Scenario s = parse_scenario(minimal + "start_state: {offset_m: -0.5, heading_deg: 10, curvature: 0.02}\n");
  EXPECT_DOUBLE_EQ(s.problem.start_state.offset_m, -0.5);
  EXPECT_DOUBLE_EQ(s.problem.start_state.heading_rad, 10 * deg);
  EXPECT_DOUBLE_EQ(s.problem.start_state.curvature, 0.02);
  EXPECT_DOUBLE_EQ(parse_scenario(minimal + "start_state: {curvature: 0.02}\n").problem.start_state.offset_m, 0.0);
  expect_error(minimal + "start_state: {heading_deg: 90}\n", {"start_state.heading_deg = 90: must be in (-90, 90)"});
  expect_error(minimal + "start_state: {offset: 1}\n", {"start_state", "offset"});
  expect_error(minimal + "start_state: {offset_m: 2e6}\n", {"start_state.offset_m", "must be within"});
}

TEST(ScenarioTest, GeodeticTestVehicle) {
  const Scenario s = parse_scenario(geodetic);
  EXPECT_EQ(s.frame, Frame::geodetic);
  ASSERT_TRUE(s.geo.has_value());
  EXPECT_NEAR(s.geo->origin().lon_deg, 108.0 + 16.0 / 60 + 8.02 / 3600, 1e-12);
  EXPECT_NEAR(s.geo->origin().lat_deg, 34.0 + 31.0 / 60 + 47.02 / 3600, 1e-12);
  EXPECT_DOUBLE_EQ(s.geo->azimuth_deg(), 0.0);
  EXPECT_NEAR(s.problem.risks.front().position.x, 13.558, 1e-3);  // 0.44" of latitude, straight ahead
  EXPECT_NEAR(s.problem.risks.front().position.y, 0.0, 1e-3);
  EXPECT_DOUBLE_EQ(s.problem.risks.front().decay, 0.03);
  EXPECT_DOUBLE_EQ(s.problem.vehicle.max_lateral_accel_mps2, 4.0);
  EXPECT_DOUBLE_EQ(s.problem.vehicle.max_steer_rad, 50 * deg);
  EXPECT_DOUBLE_EQ(s.optimizer.iga.local_radius_m, 0.1);
  EXPECT_EQ(s.optimizer.iga.seed, 18446744073709551615u);
}

TEST(ScenarioTest, GeodeticDecimalDegreesAndEastHeading) {
  const Scenario s = parse_scenario(R"yaml(
frame: geodetic
start: {lon_deg: -3.7, lat_deg: 40.4}
heading_deg: 90
risks: [{position: {lon_deg: -3.6999, lat_deg: 40.4}, peak: 1, decay: 0.02}]
vehicle: {wheelbase_m: 3, max_lateral_accel_g: 0.4, speed_mps: 4, radius_m: 2.7}
)yaml");
  EXPECT_NEAR(s.problem.risks.front().position.x, 0.0001 * deg * 6378137.0 * std::cos(40.4 * deg), 0.05);
  EXPECT_NEAR(s.problem.risks.front().position.y, 0.0, 1e-3);
}

TEST(ScenarioTest, JsonParsesLikeYaml) {
  const Scenario yaml = parse_scenario(geodetic);
  const Scenario json = parse_scenario(R"json({
  "frame": "geodetic",
  "start": {"lon_deg": "108°16'08.02\"E", "lat_deg": "34°31'47.02\"N"},
  "heading_deg": 0,
  "risks": [{"position": {"lon_deg": "108d16m08.02sE", "lat_deg": "34d31m47.46sN"}, "peak": 1.0, "decay": 0.03}],
  "vehicle": {"wheelbase_m": 3.466, "max_lateral_accel_g": 0.4, "gravity_mps2": 10, "speed_mps": 4.0,
              "radius_m": 2.41, "curvature_model": "paper", "max_steer_deg": 50},
  "optimizer": {"algorithm": "iga", "local_radius_m": 0.1, "seed": 18446744073709551615}
})json");
  EXPECT_EQ(json.frame, yaml.frame);
  EXPECT_EQ(json.geo->origin().lon_deg, yaml.geo->origin().lon_deg);
  EXPECT_EQ(json.geo->origin().lat_deg, yaml.geo->origin().lat_deg);
  EXPECT_EQ(json.problem.risks.front().position.x, yaml.problem.risks.front().position.x);
  EXPECT_EQ(json.problem.risks.front().position.y, yaml.problem.risks.front().position.y);
  EXPECT_EQ(json.problem.risks.front().decay, yaml.problem.risks.front().decay);
  EXPECT_EQ(json.problem.vehicle.max_lateral_accel_mps2, yaml.problem.vehicle.max_lateral_accel_mps2);
  EXPECT_EQ(json.problem.vehicle.curvature_model, yaml.problem.vehicle.curvature_model);
  EXPECT_EQ(json.problem.vehicle.max_steer_rad, yaml.problem.vehicle.max_steer_rad);
  EXPECT_EQ(json.optimizer.iga.local_radius_m, yaml.optimizer.iga.local_radius_m);
  EXPECT_EQ(json.optimizer.iga.seed, yaml.optimizer.iga.seed);
}

TEST(ScenarioTest, LoadsGoodFiles) {
  const Scenario yaml = load_scenario(data_dir / "good/paper-scenario-1.yaml");
  EXPECT_EQ(yaml.source, (data_dir / "good/paper-scenario-1.yaml").string());
  EXPECT_DOUBLE_EQ(yaml.problem.risks.front().position.x, 10.0);
  EXPECT_EQ(yaml.problem.vehicle.curvature_model, CurvatureModel::paper);
  const Scenario json = load_scenario(data_dir / "good/paper-scenario-1.json");
  EXPECT_EQ(json.problem.risks.front().position.x, yaml.problem.risks.front().position.x);
  EXPECT_EQ(json.problem.vehicle.max_lateral_accel_mps2, yaml.problem.vehicle.max_lateral_accel_mps2);
  EXPECT_EQ(json.problem.vehicle.curvature_model, yaml.problem.vehicle.curvature_model);
  EXPECT_EQ(json.optimizer.iga.seed, yaml.optimizer.iga.seed);
  const Scenario geo = load_scenario(data_dir / "good/test-vehicle.yaml");
  EXPECT_NEAR(geo.problem.risks.front().position.x, 13.558, 1e-3);
  EXPECT_NEAR(geo.problem.risks.front().position.y, 0.0, 1e-3);
}

TEST(ScenarioTest, BadFilesNameTheFileAndKey) {
  const std::pair<const char*, const char*> cases[] = {
      {"bad/misspelt-key.yaml", "vehicle.wheelbase: unknown key; did you mean 'wheelbase_m'?"},
      {"bad/second-risk-behind.yaml", "risks[1].position = (-5, 3) m in the path frame: the risk must lie ahead"},
      {"bad/empty.yaml", "scenario is empty"},
      {"bad/syntax.yaml", "YAML syntax error at line"},
      {"bad/latitude.json", "start.lat_deg = 91: must be in [-90, 90]"},
  };
  for (const auto& [file, part] : cases) {
    const std::string path = (data_dir / file).string();
    try {
      load_scenario(path);
      ADD_FAILURE() << file << " loaded";
    } catch (const Error& e) {
      const std::string msg = e.what();
      EXPECT_EQ(msg.rfind(path + ": ", 0), 0u) << msg;
      EXPECT_NE(msg.find(part), std::string::npos) << msg;
    }
  }
}

TEST(ScenarioTest, MissingFile) {
  const std::string path = (data_dir / "no-such-file.yaml").string();
  try {
    load_scenario(path);
    FAIL() << "loaded a missing file";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), path + ": cannot read file: No such file or directory");
  }
  try {
    load_scenario(data_dir);
    FAIL() << "loaded a directory";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot read file"), std::string::npos) << e.what();
  }
}

TEST(ScenarioTest, UnknownAndMisspeltKeys) {
  expect_error(minimal + "colour: red\n", {"colour: unknown key", "(allowed keys: frame, start"});
  expect_error(minimal + "risk: 1\n", {"risk: unknown key; did you mean 'risks'?"});
  expect_error(edit(minimal, "speed_mps", "sped_mps"), {"vehicle.sped_mps: unknown key; did you mean 'speed_mps'?"});
  expect_error(edit(minimal, "peak", "pek"), {"risks[0].pek: unknown key; did you mean 'peak'?"});
  expect_error(minimal + "optimizer: {populaton: 10}\n", {"optimizer.populaton", "did you mean 'population'?"});
  expect_error(minimal + "corridor: {left: 1, right_m: 1}\n", {"corridor.left", "did you mean 'left_m'?"});
  expect_error(minimal + "optimizer: {xyzzy: 1}\n", {"optimizer.xyzzy: unknown key (allowed keys: algorithm"});
  expect_error(edit(minimal, "  speed_mps: 4.0\n", "  speed_mps: 4.0\n  speed_mps: 5.0\n"),
               {"vehicle.speed_mps: duplicate key"});
}

TEST(ScenarioTest, MissingKeys) {
  expect_error(edit(minimal, "  speed_mps: 4.0\n", ""), {"vehicle.speed_mps: missing required key"});
  expect_error(edit(minimal, "  wheelbase_m: 3.0\n", ""), {"vehicle.wheelbase_m: missing required key"});
  expect_error(edit(minimal, "  radius_m: 2.7\n", ""), {"vehicle.radius_m: missing required key"});
  expect_error(edit(minimal, "    decay: 0.02\n", ""), {"risks[0].decay: missing required key"});
  expect_error(edit(minimal, "    peak: 1.0\n", ""), {"risks[0].peak: missing required key"});
  expect_error(edit(minimal, "  - position: [10, 0]\n    peak", "  - peak"),
               {"risks[0].position: missing required key"});
  expect_error(edit(minimal, "start: [0, 0]\n", ""), {"start: missing required key"});
  expect_error(minimal.substr(0, minimal.find("vehicle:")), {"vehicle: missing required key"});
  expect_error(minimal + "corridor: {left_m: 1}\n", {"corridor.right_m: missing required key"});
  expect_error(edit(geodetic, ", lat_deg: \"34°31'47.02\\\"N\"", ""), {"start.lat_deg: missing required key"});
}

TEST(ScenarioTest, LateralAccelNeedsExactlyOneForm) {
  expect_error(edit(minimal, "max_lateral_accel_g: 0.4", "max_lateral_accel_g: 0.4\n  max_lateral_accel_mps2: 4"),
               {"max_lateral_accel_g and max_lateral_accel_mps2 both given"});
  expect_error(edit(minimal, "  max_lateral_accel_g: 0.4\n", ""),
               {"vehicle.max_lateral_accel_mps2: missing required key", "max_lateral_accel_g"});
}

TEST(ScenarioTest, WrongTypes) {
  expect_error(edit(minimal, "speed_mps: 4.0", "speed_mps: fast"),
               {"vehicle.speed_mps: expected a finite number, got 'fast'"});
  expect_error(edit(minimal, "speed_mps: 4.0", "speed_mps: \"4\""),
               {"vehicle.speed_mps: expected a number, got the string"});
  expect_error(edit(minimal, "speed_mps: 4.0", "speed_mps: true"), {"vehicle.speed_mps", "'true'"});
  expect_error(edit(minimal, "speed_mps: 4.0", "speed_mps: [4]"), {"vehicle.speed_mps: expected a number, got a list"});
  expect_error(edit(minimal, "speed_mps: 4.0", "speed_mps:"), {"vehicle.speed_mps: expected a number"});
  expect_error(edit(minimal, "start: [0, 0]", "start: 5"), {"start: expected [x, y]"});
  expect_error(edit(minimal, "start: [0, 0]", "start: [0, 0, 0]"), {"start: expected [x, y]"});
  expect_error(edit(minimal, "start: [0, 0]", "start: [0, zero]"), {"start[1]: expected a finite number"});
  expect_error(edit(minimal, "position: [10, 0]", "position: {x: 10, y: 0}"), {"risks[0].position: expected [x, y]"});
  expect_error(edit(geodetic, geodetic_start, "start: [1, 2]"), {"start: expected {lon_deg, lat_deg}"});
  expect_error(edit(geodetic, "lon_deg: 108d16m08.02sE", "lon_deg: [108]"),
               {"risks[0].position.lon_deg: expected an angle"});
  expect_error(edit(geodetic, "lon_deg: 108d16m08.02sE", "lon_deg: 108x16"), {"risks[0].position.lon_deg", "108x16"});
  expect_error(edit(geodetic, "lon_deg: 108d16m08.02sE", "lon_deg: 34d31m47.46sN"),
               {"risks[0].position.lon_deg", "E or W"});
  expect_error(minimal.substr(0, minimal.find("vehicle:")) + "vehicle: 3\n", {"vehicle: expected a mapping"});
  expect_error("start: [0, 0]\nrisks: {position: [10, 0]}\nvehicle: {}\n", {"risks: expected a list"});
  expect_error(minimal + "frame: geodetc\n",
               {"frame: 'geodetc' is not one of local, geodetic; did you mean 'geodetic'?"});
  expect_error(minimal + "risk_distance: centre\n", {"risk_distance", "did you mean 'center'?"});
  expect_error(minimal + "vehicle_model: x\n", {"vehicle_model: unknown key"});
  expect_error(edit(minimal, "radius_m: 2.7", "radius_m: 2.7\n  curvature_model: bicycle"),
               {"vehicle.curvature_model", "lateral_accel, paper"});
  expect_error(minimal + "optimizer: {algorithm: pso}\n", {"optimizer.algorithm: 'pso' is not one of fast, iga"});
  expect_error(minimal + "optimizer: {population: 10.5}\n",
               {"optimizer.population: expected a whole number, got '10.5'"});
  expect_error(minimal + "optimizer: {population: \"100\"}\n",
               {"optimizer.population: expected a whole number, got the string"});
  expect_error(minimal + "optimizer: {generations: 99999999999}\n",
               {"optimizer.generations = 99999999999: must be in"});
  expect_error(minimal + "optimizer: {seed: -1}\n", {"optimizer.seed: expected a non-negative whole number, got '-1'"});
  expect_error(minimal + "optimizer: {seed: 18446744073709551616}\n",
               {"optimizer.seed = 18446744073709551616: must be in"});
}

TEST(ScenarioTest, NonFiniteNumbers) {
  for (const char* bad : {".nan", ".NaN", ".inf", "-.inf", "+.Inf", "nan", "inf", "1e999"}) {
    expect_error(edit(minimal, "decay: 0.02", std::string("decay: ") + bad),
                 {"risks[0].decay: expected a finite number"});
    expect_error(edit(minimal, "wheelbase_m: 3.0", std::string("wheelbase_m: ") + bad), {"vehicle.wheelbase_m"});
  }
  expect_error(minimal + "heading_deg: .inf\n", {"heading_deg: expected a finite number"});
  expect_error(minimal + "optimizer: {mutation_rate: .nan}\n", {"optimizer.mutation_rate: expected a finite number"});
}

TEST(ScenarioTest, RangeChecksNameTheKey) {
  expect_error(edit(minimal, "speed_mps: 4.0", "speed_mps: -1"), {"vehicle.speed_mps = -1: must be > 0"});
  expect_error(edit(minimal, "speed_mps: 4.0", "speed_mps: 0"), {"vehicle.speed_mps = 0: must be > 0"});
  expect_error(edit(minimal, "wheelbase_m: 3.0", "wheelbase_m: 0"), {"vehicle.wheelbase_m = 0: must be > 0"});
  expect_error(edit(minimal, "wheelbase_m: 3.0", "wheelbase_m: -3"), {"vehicle.wheelbase_m = -3: must be > 0"});
  expect_error(edit(minimal, "radius_m: 2.7", "radius_m: 0"), {"vehicle.radius_m = 0: must be > 0"});
  expect_error(edit(minimal, "radius_m: 2.7", "radius_m: -2.7"), {"vehicle.radius_m = -2.7: must be > 0"});
  expect_error(edit(minimal, "peak: 1.0", "peak: 0"), {"risks[0].peak = 0: must be > 0"});
  expect_error(edit(minimal, "peak: 1.0", "peak: -1"), {"risks[0].peak = -1: must be > 0"});
  expect_error(edit(minimal, "decay: 0.02", "decay: 0"), {"risks[0].decay = 0: must be > 0"});
  expect_error(edit(minimal, "decay: 0.02", "decay: -0.02"), {"risks[0].decay = -0.02: must be > 0"});
  expect_error(edit(minimal, "max_lateral_accel_g: 0.4", "max_lateral_accel_g: 0"),
               {"vehicle.max_lateral_accel_g = 0: must be > 0"});
  expect_error(edit(minimal, "radius_m: 2.7", "radius_m: 2.7\n  gravity_mps2: -9.8"),
               {"vehicle.gravity_mps2 = -9.8: must be > 0"});
  expect_error(edit(minimal, "radius_m: 2.7", "radius_m: 2.7\n  max_curvature: 0"),
               {"vehicle.max_curvature = 0: must be > 0"});
  for (const char* angle : {"0", "90", "120", "-10"}) {
    expect_error(edit(minimal, "radius_m: 2.7", std::string("radius_m: 2.7\n  max_heading_deg: ") + angle),
                 {std::string("vehicle.max_heading_deg = ") + angle + ": must be in (0, 90)"});
  }
  expect_error(edit(minimal, "radius_m: 2.7", "radius_m: 2.7\n  max_steer_deg: 90"),
               {"vehicle.max_steer_deg = 90: must be in (0, 90)"});
  expect_error(edit(minimal, "radius_m: 2.7", "radius_m: 2.7\n  max_steer_rate_deg_s: 0"),
               {"vehicle.max_steer_rate_deg_s = 0: must be > 0"});
  expect_error(edit(minimal, "radius_m: 2.7", "radius_m: 2.7\n  max_steer_rate_deg_s: -90"),
               {"vehicle.max_steer_rate_deg_s = -90: must be > 0"});
  expect_error(minimal + "corridor: {left_m: -1, right_m: 2}\n", {"corridor.left_m = -1: must be >= 0"});
  expect_error(minimal + "corridor: {left_m: 0, right_m: 0}\n", {"corridor: left_m and right_m are both 0"});
  expect_error(edit(geodetic, "lat_deg: \"34°31'47.02\\\"N\"", "lat_deg: 91"),
               {"start.lat_deg = 91: must be in [-90, 90]"});
  expect_error(edit(geodetic, "lon_deg: 108d16m08.02sE", "lon_deg: 181"),
               {"risks[0].position.lon_deg = 181: must be in [-180, 180]"});
  expect_error(minimal + "optimizer: {population: 2}\n", {"population"});
  expect_error(minimal + "optimizer: {mutation_rate: 1.5}\n", {"mutation_rate"});
}

/// Two risks of a class on opposite sides, 15 m apart (docs/model.md §12); the numbers illustrate.
const std::string two_risks = R"yaml(
start: [0, 0]
risk_classes:
  mine: {peak: 2.0, decay: 0.1, radius_m: 3.0}
  fire: {peak: 1.0, decay: 0.05}
risks:
  - {position: [10, 2], class: mine}
  - {position: [25, -2], class: fire, peak: 1.5}
  - {position: [40, 0], peak: 0.5, decay: 0.02}
vehicle:
  wheelbase_m: 3.0
  max_lateral_accel_g: 0.4
  speed_mps: 4.0
  radius_m: 2.7
)yaml";

TEST(ScenarioTest, SeveralRisksTakeTheirClassesValues) {
  const Scenario s = parse_scenario(two_risks);
  ASSERT_EQ(s.problem.risks.size(), 3u);
  const RiskPoint &mine = s.problem.risks[0], &fire = s.problem.risks[1], &plain = s.problem.risks[2];
  EXPECT_DOUBLE_EQ(mine.position.y, 2.0);
  EXPECT_DOUBLE_EQ(mine.peak, 2.0);
  EXPECT_DOUBLE_EQ(mine.decay, 0.1);
  EXPECT_EQ(mine.radius_m, std::optional<double>(3.0));
  EXPECT_DOUBLE_EQ(fire.peak, 1.5);  // the entry's own value before its class's
  EXPECT_DOUBLE_EQ(fire.decay, 0.05);
  EXPECT_FALSE(fire.radius_m);  // the vehicle's radius_m
  EXPECT_DOUBLE_EQ(plain.peak, 0.5);
  EXPECT_FALSE(plain.radius_m);
}

TEST(ScenarioTest, BadRisksNameTheKey) {
  expect_error(edit(two_risks, "class: fire,", "class: smoke,"), {"risks[1].class: unknown class \"smoke\"", "fire, mine"});
  expect_error(edit(two_risks, "{position: [40, 0], peak: 0.5, decay: 0.02}", "{position: [40, 0], peak: 0.5}"),
               {"risks[2].decay: missing required key (or a class that gives it)"});
  expect_error(edit(two_risks, "fire: {peak: 1.0, decay: 0.05}", "fire: {peak: 1.0, decay: -1}"),
               {"risk_classes.fire.decay = -1: must be > 0"});
  expect_error(edit(two_risks, "fire: {peak: 1.0", "fire: {heat: 1.0"), {"risk_classes.fire.heat: unknown key"});
  expect_error(edit(two_risks, "radius_m: 3.0}", "radius_m: 20.0}"), {"risks[0].position", "inside the vehicle circle"});
  std::string many = "start: [0, 0]\nrisks:\n";
  for (int i = 0; i < 101; ++i) many += fmt::format("  - {{position: [{}, 5], peak: 1, decay: 0.1}}\n", 10 + i);
  many += "vehicle: {wheelbase_m: 3.0, max_lateral_accel_g: 0.4, speed_mps: 4.0, radius_m: 2.7}\n";
  expect_error(many, {"risks: 101 risk points given, at most 100"});
  expect_error(edit(minimal, "risks:\n  - position: [10, 0]\n    peak: 1.0\n    decay: 0.02\n", "risks: []\n"),
               {"risks: no risk point given"});
  expect_error(edit(minimal, "decay: 0.02", "decay: 0.02\n    radius_m: 0"), {"risks[0].radius_m = 0: must be > 0"});
}

// A hostile run found a class's radius_m refused for one risk (the paper's planner keeps R_V): one
// risk with a keep-out radius of its own is read, and is the chain's (plan_chain).
TEST(ScenarioTest, OneRiskMayHaveItsOwnKeepOutRadius) {
  const Scenario s = parse_scenario(edit(minimal, "decay: 0.02", "decay: 0.02\n    radius_m: 3"));
  EXPECT_EQ(s.problem.risks.at(0).radius_m, 3.0);
  EXPECT_THROW(single_risk(s.problem), Error);  // not the paper's planner's: its keep-out is vehicle.radius_m
}

TEST(ScenarioTest, NotAScenario) {
  expect_error("", {"scenario is empty"});
  expect_error("# only a comment\n\n# and another\n", {"scenario is empty"});
  expect_error("start: [0, 0\nrisks: 1\n", {"YAML syntax error at line 2"});
  expect_error("{{{ not yaml", {"YAML syntax error at line 1"});
  expect_error("- start\n- risks\n", {"the top level must be a mapping", "got a list"});
  expect_error("just some words", {"the top level must be a mapping", "got a scalar"});
  expect_error("\"a\\nb\": 1\n", {"unknown key"});  // a key with a newline still gives one line
}

TEST(ScenarioTest, TextOnWhichYamlLoadAllLoopsIsRefused) {
  // Regression (fuzz_scenario, fuzz/corpus/scenario/regression-loadall-loops.yaml): yaml-cpp 0.7's
  // LoadAll never returned on this text, a byte-order mark, a directive and a second document.
  expect_error("\xef\xbb\xbf%.2\n---\n [!0, 0]\n,..\n-um\n", {"more than one document"});
}

TEST(ScenarioTest, CyclicAliasesAndAliasBombsAreRefused) {
  // Regression (fuzz_scenario, fuzz/corpus/scenario/regression-cyclic-alias.yaml): an alias inside
  // its own anchor made the tag check recurse until the stack overflowed.
  expect_error("start: &a [0, 0ition: *a, ]\n", {"nests deeper than 64 levels"});
  // Nine aliases of nine aliases, seven levels: 9^7 nodes once expanded.
  std::string bomb = "a: &a [x, x, x, x, x, x, x, x, x]\n";
  for (char c = 'b'; c <= 'g'; ++c) {
    const std::string prev = std::string("*") + static_cast<char>(c - 1);
    bomb += fmt::format("{0}: &{0} [{1}, {1}, {1}, {1}, {1}, {1}, {1}, {1}, {1}]\n", c, prev);
  }
  expect_error(bomb, {"holds more than 100000 nodes"});
}

TEST(ScenarioTest, RiskBehindTheStartIsRejected) {
  expect_error(edit(minimal, "position: [10, 0]", "position: [-5, 0]"), {"risk"});
  expect_error(edit(minimal, "position: [10, 0]", "position: [0, 8]"), {"risk"});  // abreast
}

TEST(ScenarioTest, RiskInsideTheVehicleCircleIsRejected) {
  expect_error(edit(minimal, "position: [10, 0]", "position: [1, 0]"), {"risk", "radius"});
}

TEST(ScenarioTest, RiskTooCloseToAvoidIsRejected) {
  // 3 m ahead, R_V 2.7: within 45 deg the best clearance is 3 sin 45 = 2.12 m < 2.7 m.
  expect_error(edit(minimal, "position: [10, 0]", "position: [3, 0]"), {"risk"});
}

TEST(ScenarioTest, ToString) {
  EXPECT_STREQ(to_string(Frame::local), "local");
  EXPECT_STREQ(to_string(Frame::geodetic), "geodetic");
  EXPECT_STREQ(to_string(RiskDistance::edge), "edge");
  EXPECT_STREQ(to_string(RiskDistance::center), "center");
  EXPECT_STREQ(to_string(CurvatureModel::lateral_accel), "lateral_accel");
  EXPECT_STREQ(to_string(CurvatureModel::paper), "paper");
}

}  // namespace
// Issue #16: a road that bends, as [x, y] points: the path frame's origin is the start projected
// onto it, +X the road's direction there, and the risks are converted with it.
TEST(ScenarioTest, GlobalPathInTheLocalFrame) {
  const Scenario s = parse_scenario(R"yaml(
start: [2, 0.5]
global_path: [[0, 0], [10, 0], [20, 10], [30, 20]]
risks: [{position: [15, 6], peak: 1, decay: 0.05}]
vehicle: {wheelbase_m: 3, max_lateral_accel_g: 0.4, speed_mps: 4, radius_m: 2.7}
)yaml");
  ASSERT_TRUE(s.problem.road.has_value());
  const Road& road = *s.problem.road;
  // The start projects onto the origin: it lies on the road's normal there, 0.5 m and more off.
  const Vec2 start = s.plane.to_path({2, 0.5});
  EXPECT_NEAR(start.x, 0.0, 1e-6);
  EXPECT_GT(start.y, 0.5);  // the spline dips below y = 0 between its first two points
  EXPECT_NEAR(road.at(0.0).position.x, 0.0, 1e-9);  // s = 0 at the path frame's origin
  EXPECT_NEAR(road.at(0.0).heading_rad, 0.0, 1e-9);
  const Vec2 back = s.plane.from_path(road.at(road.end_s()).position);
  EXPECT_NEAR(back.x, 30.0, 1e-6);
  EXPECT_NEAR(back.y, 20.0, 1e-6);
  const Vec2 risk = s.plane.from_path(s.problem.risks[0].position);
  EXPECT_NEAR(risk.x, 15.0, 1e-9);
  EXPECT_NEAR(risk.y, 6.0, 1e-9);
}

TEST(ScenarioTest, BadGlobalPathsNameTheKey) {
  const std::string base = "start: [0, 0]\nrisks: [{position: [15, 6], peak: 1, decay: 0.05}]\n"
                           "vehicle: {wheelbase_m: 3, max_lateral_accel_g: 0.4, speed_mps: 4, radius_m: 2.7}\n";
  expect_error(base + "global_path: [[0, 0]]\n", {"global_path: 1 points given, at least 2"});
  expect_error(base + "global_path: [[0, 0], [10, 0], [0, 0.5]]\n", {"global_path[1]: the road turns by"});
  expect_error(base + "global_path: [[0, 0], [30, 0]]\nheading_deg: 10\n", {"give either global_path"});
  expect_error(base + "global_path: road.geojson\n", {"global_path: expected a list of [x, y] points (frame local)"});
  expect_error(base + "global_path: [[0, 0], [15, 0]]\n", {"global_path: ends", "past the last risk"});
  expect_error(base + "global_path: [[0, 30], [40, 30]]\n", {"start: 30 m from global_path"});
}

}  // namespace riskpath
