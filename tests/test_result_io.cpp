// Result JSON, waypoint CSV, GeoJSON and atomic file writes (src/io/result_io.cpp).

#include "riskpath/io/result_io.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "output_checks.hpp"
#include "riskpath/error.hpp"

namespace riskpath {
namespace {

using nlohmann::json;

/// The paper's published scenario-1 solution (docs/model.md §7).
constexpr AvoidanceParams published_1{0.967, 4.281, 4.055, 8.420, 5.227};

/// Paper scenario 1 (§6) in a local frame, with g = 10 and the paper's curvature model.
Scenario scenario_1() {
  Scenario s;
  s.source = "scenario-1";
  s.problem.risks = {RiskPoint{{10.0, 0.0}, 1.0, 0.02}};
  s.problem.vehicle.max_lateral_accel_mps2 = 4.0;
  s.problem.vehicle.curvature_model = CurvatureModel::paper;
  s.optimizer.algorithm = Algorithm::iga;  // planned_result() below fakes an IGA run
  return s;
}

/// Scenario 1 placed at the paper's test site (§7), the global path running north.
Scenario geodetic_scenario_1() {
  Scenario s = scenario_1();
  s.frame = Frame::geodetic;
  s.geo.emplace(GeoPoint{108.268894, 34.529728}, 0.0);
  return s;
}

AvoidancePath path_of(const Scenario& scenario, const AvoidanceParams& params) {
  return AvoidancePath(Fitness(scenario.problem).anchor(), params);
}

/// The risk of `path` in the scenario's field.
double risk_of(const Scenario& scenario, const AvoidancePath& path) {
  const PlanningProblem& p = scenario.problem;
  return RiskField(single_risk(p), p.vehicle.radius_m, p.risk_distance).path_risk(path);
}

/// A planned result for the published points, with one generation before and one after feasibility.
PlanResult planned_result(const Scenario& scenario) {
  PlanResult result;
  result.status = PlanStatus::planned;
  result.params = published_1;
  result.evaluation = Fitness(scenario.problem).evaluate(published_1);
  result.optimizer.generations = 2;
  result.optimizer.evaluations = 200;
  result.optimizer.history = {{0.0, 3.5, 0}, {21.6, 0.0, 4}};
  result.runtime_ms = 12.5;
  return result;
}

void expect_number_keys(const json& object, std::initializer_list<const char*> keys) {
  for (const char* key : keys) EXPECT_TRUE(object.contains(key) && object[key].is_number()) << key;
}

void expect_point(const json& point, double x, double y) {
  ASSERT_TRUE(point.is_array());
  ASSERT_EQ(point.size(), 2u);
  EXPECT_NEAR(point[0].get<double>(), x, 1e-9);
  EXPECT_NEAR(point[1].get<double>(), y, 1e-9);
}

TEST(ResultIoTest, PlanJsonHasEveryKey) {
  const Scenario scenario = scenario_1();
  const json j = plan_to_json(scenario, planned_result(scenario), {});

  EXPECT_EQ(j.at("status"), "ok");
  EXPECT_EQ(j.at("frame").at("type"), "local");
  expect_point(j.at("frame").at("origin"), 0.0, 0.0);
  EXPECT_TRUE(j["frame"]["heading_deg"].is_number());

  ASSERT_EQ(j.at("control_points").size(), 11u);
  expect_point(j["control_points"][3], 4.055, 5.227);
  expect_point(j["control_points"][5], 10.0, 5.227);
  expect_point(j["control_points"][10], 20.0, 0.0);
  expect_number_keys(j.at("params"), {"x1", "x2", "x3", "x4", "h"});
  EXPECT_EQ(j["params"]["h"].get<double>(), 5.227);

  const json& m = j.at("metrics");
  expect_number_keys(m, {"risk", "length_m", "travel_time_s", "max_curvature", "max_lateral_accel_mps2",
                         "max_heading_deg", "min_distance_m"});
  EXPECT_EQ(m.at("feasible"), true);
  EXPECT_TRUE(m.at("violations").is_array() && m["violations"].empty());

  expect_number_keys(j.at("limits"), {"max_curvature", "max_heading_deg", "radius_m", "max_lateral_accel_mps2",
                                      "speed_mps"});
  EXPECT_NEAR(j["limits"]["max_curvature"].get<double>(), 0.3105, 1e-4);
  EXPECT_NEAR(j["limits"]["max_heading_deg"].get<double>(), 45.0, 1e-12);
  EXPECT_EQ(j["limits"]["curvature_model"], "paper");

  expect_point(j.at("risk").at("position"), 10.0, 0.0);
  expect_number_keys(j["risk"], {"peak", "decay"});
  EXPECT_EQ(j["risk"]["distance"], "edge");
  EXPECT_FALSE(j["risk"].contains("position_geodetic"));

  const json& opt = j.at("optimizer");
  EXPECT_EQ(opt.at("algorithm"), "iga");
  expect_number_keys(opt, {"seed", "population", "generations", "evaluations"});
  EXPECT_EQ(opt["evaluations"], 200);
  ASSERT_EQ(opt.at("history").size(), 2u);
  EXPECT_TRUE(opt["history"][0].is_null());  // nothing feasible yet
  EXPECT_EQ(opt["history"][1].get<double>(), 21.6);
  EXPECT_EQ(j.at("runtime_ms").get<double>(), 12.5);

  ASSERT_FALSE(j.at("waypoints").empty());
  expect_number_keys(j["waypoints"][0], {"s", "x", "y", "heading_deg", "curvature"});
  EXPECT_FALSE(j["waypoints"][0].contains("lon_deg"));
  EXPECT_FALSE(j.contains("control_points_geodetic"));
}

TEST(ResultIoTest, InfeasiblePlanCarriesNoPath) {
  const Scenario scenario = scenario_1();
  PlanResult result;
  result.status = PlanStatus::infeasible;
  result.reasons = {"min_distance 0.5 <= 2.7 m"};
  result.optimizer.history = {{0.0, 1.0, 0}};
  const json j = plan_to_json(scenario, result, {});

  EXPECT_EQ(j.at("status"), "infeasible");
  ASSERT_EQ(j.at("reasons").size(), 1u);
  EXPECT_EQ(j["reasons"][0], "min_distance 0.5 <= 2.7 m");
  for (const char* key : {"optimizer", "runtime_ms", "limits", "risk", "frame"}) EXPECT_TRUE(j.contains(key)) << key;
  for (const char* key : {"control_points", "params", "waypoints", "metrics", "control_points_geodetic"}) {
    EXPECT_FALSE(j.contains(key)) << key;
  }
}

TEST(ResultIoTest, NonFiniteNumbersBecomeNull) {
  const Scenario scenario = scenario_1();
  PlanResult result = planned_result(scenario);
  result.runtime_ms = std::numeric_limits<double>::quiet_NaN();
  result.optimizer.history = {{std::numeric_limits<double>::infinity(), 0.0, 1}};
  const json j = plan_to_json(scenario, result, {});
  EXPECT_TRUE(j.at("runtime_ms").is_null());
  EXPECT_TRUE(j.at("optimizer").at("history")[0].is_null());
}

TEST(ResultIoTest, EvaluationJsonOfFeasibleAndInfeasibleCurves) {
  const Scenario scenario = scenario_1();
  const json ok = evaluation_to_json(scenario, published_1, {});
  EXPECT_EQ(ok.at("status"), "ok");
  EXPECT_FALSE(ok.contains("optimizer"));
  EXPECT_FALSE(ok.contains("runtime_ms"));
  EXPECT_NEAR(ok.at("metrics").at("risk").get<double>(), 21.6041, 1e-4);
  EXPECT_NEAR(ok["metrics"]["length_m"].get<double>(), 23.3322, 1e-3);

  AvoidanceParams close = published_1;
  close.h = 1.0;  // passes 1 m from the risk, inside the 2.7 m circle
  const json bad = evaluation_to_json(scenario, close, {});
  EXPECT_EQ(bad.at("status"), "infeasible");
  EXPECT_EQ(bad.at("metrics").at("feasible"), false);
  const json& violations = bad["metrics"].at("violations");
  ASSERT_FALSE(violations.empty());
  bool min_distance = false;
  for (const json& v : violations) {
    EXPECT_TRUE(v.at("limit").is_string() && v.at("message").is_string());
    expect_number_keys(v, {"value", "bound"});
    min_distance = min_distance || v["limit"] == "min_distance";
  }
  EXPECT_TRUE(min_distance);
  EXPECT_FALSE(bad.at("waypoints").empty());  // the given curve, feasible or not
}

TEST(ResultIoTest, WaypointsRunFromP0ToP10) {
  const Scenario scenario = scenario_1();
  const json j = evaluation_to_json(scenario, published_1, OutputOptions{0.5});
  const json& w = j.at("waypoints");
  ASSERT_GE(w.size(), 2u);
  EXPECT_EQ(w.front().at("s").get<double>(), 0.0);
  EXPECT_NEAR(w.front().at("x").get<double>(), 0.0, 1e-12);
  EXPECT_NEAR(w.front().at("y").get<double>(), 0.0, 1e-12);
  EXPECT_NEAR(w.back().at("s").get<double>(), j["metrics"]["length_m"].get<double>(), 1e-9);
  EXPECT_NEAR(w.back().at("x").get<double>(), 20.0, 1e-9);
  EXPECT_NEAR(w.back().at("y").get<double>(), 0.0, 1e-9);
  for (std::size_t i = 1; i < w.size(); ++i) EXPECT_GT(w[i]["s"].get<double>(), w[i - 1]["s"].get<double>());
}

TEST(ResultIoTest, CsvHasHeaderAndOneRowPerWaypoint) {
  const OutputOptions options{0.25};
  for (const Scenario& scenario : {scenario_1(), geodetic_scenario_1()}) {
    const bool geodetic = scenario.frame == Frame::geodetic;
    const std::string csv = waypoints_csv(scenario, output_samples(path_of(scenario, published_1), options), options.frame);
    std::istringstream lines(csv);
    std::string header;
    std::getline(lines, header);
    EXPECT_EQ(header, geodetic ? "s,x,y,heading_deg,curvature,lon_deg,lat_deg" : "s,x,y,heading_deg,curvature");
    std::size_t rows = 0;
    for (std::string line; std::getline(lines, line); ++rows) {
      EXPECT_EQ(std::count(line.begin(), line.end(), ','), geodetic ? 6 : 4) << line;
    }
    EXPECT_EQ(rows, evaluation_to_json(scenario, published_1, options).at("waypoints").size());
  }
}

TEST(ResultIoTest, GeodeticJsonCarriesLonLat) {
  const Scenario scenario = geodetic_scenario_1();
  const json j = evaluation_to_json(scenario, published_1, {});
  EXPECT_EQ(j.at("frame").at("type"), "geodetic");
  EXPECT_NEAR(j["frame"].at("origin").at("lon_deg").get<double>(), 108.268894, 1e-12);
  EXPECT_NEAR(j["frame"]["origin"].at("lat_deg").get<double>(), 34.529728, 1e-12);
  EXPECT_EQ(j["frame"].at("azimuth_deg").get<double>(), 0.0);
  ASSERT_EQ(j.at("control_points_geodetic").size(), 11u);
  const json& p0 = j["control_points_geodetic"][0];
  EXPECT_NEAR(p0[0].get<double>(), 108.268894, 1e-9);
  EXPECT_NEAR(p0[1].get<double>(), 34.529728, 1e-9);
  // The global path runs north: P10 is 20 m north (about 0.00018 deg of latitude), same longitude.
  const json& p10 = j["control_points_geodetic"][10];
  EXPECT_NEAR(p10[0].get<double>(), 108.268894, 1e-9);
  EXPECT_NEAR(p10[1].get<double>() - 34.529728, 20.0 / 110900.0, 2e-6);
  EXPECT_TRUE(j.at("risk").at("position_geodetic").is_array());
  expect_number_keys(j.at("waypoints")[0], {"lon_deg", "lat_deg"});
}

TEST(ResultIoTest, GeoJsonIsAFeatureCollectionInLonLat) {
  const Scenario scenario = geodetic_scenario_1();
  const AvoidancePath path = path_of(scenario, published_1);
  const json g = path_geojson(scenario, output_samples(path, {}), risk_of(scenario, path));
  testing::expect_valid_geojson(g);

  const json& avoidance = g.at("features")[0];
  EXPECT_EQ(avoidance["properties"]["name"], "avoidance_path");
  EXPECT_NEAR(avoidance["properties"].at("length_m").get<double>(), path.length(), 1e-12);
  const json& first = avoidance["geometry"]["coordinates"][0];
  EXPECT_NEAR(first[0].get<double>(), 108.268894, 1e-9);  // [lon, lat], not [lat, lon]
  EXPECT_NEAR(first[1].get<double>(), 34.529728, 1e-9);
  EXPECT_EQ(g["features"][2]["properties"]["radius_m"].get<double>(), 2.7);
}

/// Every number of `coordinates` (nested arrays) has at most 6 decimals.
void expect_six_decimals(const json& coordinates) {
  if (coordinates.is_array()) {
    for (const json& c : coordinates) expect_six_decimals(c);
    return;
  }
  const std::string text = coordinates.dump();
  const std::size_t dot = text.find('.');
  EXPECT_TRUE(dot == std::string::npos || text.size() - dot - 1 <= 6) << text;
}

// Issue #13: coordinates carried 14 decimals, and a route across ±180° was one LineString that
// ran the wrong way round the globe.
TEST(ResultIoTest, GeoJsonHasSixDecimalsAndIsCutAtTheAntimeridian) {
  Scenario scenario = scenario_1();
  scenario.frame = Frame::geodetic;
  scenario.geo.emplace(GeoPoint{179.99995, -16.5}, 90.0);  // Fiji, heading east across 180°
  const AvoidancePath path = path_of(scenario, published_1);
  const json g = path_geojson(scenario, output_samples(path, {}), risk_of(scenario, path));
  testing::expect_valid_geojson(g);
  for (const json& feature : g.at("features")) expect_six_decimals(feature.at("geometry").at("coordinates"));
  for (int i : {0, 1}) {  // the avoidance path and the global path
    const json& geometry = g.at("features")[i].at("geometry");
    ASSERT_EQ(geometry.at("type"), "MultiLineString") << i;
    const json& parts = geometry.at("coordinates");
    ASSERT_EQ(parts.size(), 2u);
    EXPECT_EQ(parts[0].back()[0].get<double>(), 180.0);
    EXPECT_EQ(parts[1].front()[0].get<double>(), -180.0);
    EXPECT_EQ(parts[0].back()[1], parts[1].front()[1]);  // the same latitude on both sides
    for (const json& p : parts[0]) EXPECT_GT(p[0].get<double>(), 179.9);
    for (const json& p : parts[1]) EXPECT_LT(p[0].get<double>(), -179.9);
  }
  // Away from the antimeridian the lines stay LineStrings.
  EXPECT_EQ(path_geojson(geodetic_scenario_1(), output_samples(path_of(geodetic_scenario_1(), published_1), {}), 0.0)
                .at("features")[0].at("geometry").at("type"),
            "LineString");
}

TEST(ResultIoTest, GeoJsonNeedsAGeodeticScenario) {
  const Scenario scenario = scenario_1();
  EXPECT_THROW(path_geojson(scenario, output_samples(path_of(scenario, published_1), {}), 0.0), Error);
}

TEST(ResultIoTest, SpacingMustBePositive) {
  const Scenario scenario = scenario_1();
  EXPECT_THROW(evaluation_to_json(scenario, published_1, OutputOptions{0.0}), Error);
  EXPECT_THROW(output_samples(path_of(scenario, published_1), OutputOptions{-1.0}), Error);
}

TEST(ResultIoTest, WriteFileAtomicReplacesTheFileWhole) {
  const auto dir = testing::fresh_temp_dir("result-io-replace");
  const auto file = dir / "result.json";
  write_file_atomic(file, "first");
  write_file_atomic(file, "second, longer");
  EXPECT_EQ(testing::read_text(file), "second, longer");
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), {}), 1);  // no temporary left behind
  std::filesystem::remove_all(dir);
}

TEST(ResultIoTest, WriteFileAtomicLeavesNothingWhenTheDirectoryIsMissing) {
  const auto dir = testing::fresh_temp_dir("result-io-missing");
  const auto file = dir / "no-such-dir" / "result.json";
  try {
    write_file_atomic(file, "content");
    FAIL() << "expected an Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(file.string() + ": cannot write: "), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(file.parent_path()));
  EXPECT_TRUE(std::filesystem::is_empty(dir));
  std::filesystem::remove_all(dir);
}

TEST(ResultIoTest, WriteFileAtomicFailsOnADirectory) {
  const auto dir = testing::fresh_temp_dir("result-io-onto-dir");
  std::filesystem::create_directory(dir / "target");
  EXPECT_THROW(write_file_atomic(dir / "target", "content"), Error);
  EXPECT_TRUE(std::filesystem::is_directory(dir / "target"));
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), {}), 1);  // the temporary is gone
  std::filesystem::remove_all(dir);
}

TEST(ResultIoTest, StagedFileRollBackPutsTheReplacedFileBack) {
  const auto dir = testing::fresh_temp_dir("result-io-roll-back");
  const auto names = [&] {
    std::vector<std::string> n;
    for (const auto& e : std::filesystem::directory_iterator(dir)) n.push_back(e.path().filename());
    std::sort(n.begin(), n.end());
    return n;
  };
  std::ofstream(dir / "old.json") << "old";
  std::ofstream(dir / "stale.csv") << "stale";
  {
    StagedFile replaced(dir / "old.json");
    StagedFile created(dir / "new.json");
    StagedFile removed(dir / "stale.csv", StagedFile::Removal{});
    for (StagedFile* f : {&replaced, &created}) f->write("new");
    for (StagedFile* f : {&replaced, &created, &removed}) f->commit();
    EXPECT_EQ(testing::read_text(dir / "old.json"), "new");
    EXPECT_FALSE(std::filesystem::exists(dir / "stale.csv"));
    for (StagedFile* f : {&replaced, &created, &removed}) EXPECT_TRUE(f->roll_back());
  }
  EXPECT_EQ(testing::read_text(dir / "old.json"), "old");
  EXPECT_EQ(testing::read_text(dir / "stale.csv"), "stale");
  EXPECT_EQ(names(), (std::vector<std::string>{"old.json", "stale.csv"}));  // no new file, temporary or backup
  {
    StagedFile replaced(dir / "old.json");
    replaced.write("new");
    replaced.commit();
  }  // destroyed committed: the commit stands
  EXPECT_EQ(testing::read_text(dir / "old.json"), "new");
  EXPECT_EQ(names(), (std::vector<std::string>{"old.json", "stale.csv"}));
  std::filesystem::remove_all(dir);
}

TEST(ResultIoTest, OutputWithASecondNameIsRefused) {
  const auto dir = testing::fresh_temp_dir("result-io-hard-link");
  std::ofstream(dir / "a.json") << "a";
  std::filesystem::create_hard_link(dir / "a.json", dir / "b.json");
  EXPECT_THROW(write_file_atomic(dir / "b.json", "new"), Error);
  EXPECT_EQ(testing::read_text(dir / "a.json"), "a");
  EXPECT_EQ(std::filesystem::hard_link_count(dir / "a.json"), 2u);
  // The second name a run committing the file just now keeps as its backup is not the user's:
  // parallel writers of one file were refused as "2 names" while another committed.
  std::ofstream(dir / "c.json") << "c";
  std::filesystem::create_hard_link(dir / "c.json", dir / ".c.json.4242.7.old");
  write_file_atomic(dir / "c.json", "new");
  EXPECT_EQ(testing::read_text(dir / "c.json"), "new");
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace riskpath
