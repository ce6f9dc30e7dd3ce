// The `riskpath` command line (tools/riskpath.cpp), run as a separate process.

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <nlohmann/json.hpp>

#include "output_checks.hpp"

namespace {

using nlohmann::json;
namespace fs = std::filesystem;
using riskpath::testing::fresh_temp_dir;
using riskpath::testing::read_text;

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::string quoted(const fs::path& path) { return "'" + path.string() + "'"; }

/// A file of the source tree, quoted for the shell.
std::string source(const std::string& relative) { return quoted(fs::path(RISKPATH_SOURCE_DIR) / relative); }

struct CliRun {
  int exit_code = -1;
  std::string out;
  std::string err;
  json out_json() const { return json::parse(out); }
  std::vector<std::string> err_lines() const { return lines_of(err); }
};

/// Runs `[env] riskpath <args>`, capturing stdout and stderr through temporary files removed afterwards.
CliRun run_cli(const std::string& args, const std::string& env = {}) {
  static std::atomic<int> counter{0};
  const fs::path capture = fresh_temp_dir(fmt::format("cli-capture-{}", counter++));
  const fs::path out = capture / "stdout";
  const fs::path err = capture / "stderr";
  const std::string command = fmt::format("{}{} {} >{} 2>{}", env, quoted(RISKPATH_CLI), args, quoted(out), quoted(err));
  const int status = std::system(command.c_str());
  CliRun run{WIFEXITED(status) ? WEXITSTATUS(status) : -1, read_text(out), read_text(err)};
  fs::remove_all(capture);
  return run;
}

/// Runs a shell command line as is (its own redirections), stderr captured; `{cli}` stands for riskpath.
CliRun run_shell(const std::string& line) {
  static std::atomic<int> counter{0};
  const fs::path capture = fresh_temp_dir(fmt::format("cli-shell-{}", counter++));
  std::string command = line;
  for (std::size_t at; (at = command.find("{cli}")) != std::string::npos;) command.replace(at, 5, quoted(RISKPATH_CLI));
  command = fmt::format("{{ {} ; }} 2>{}", command, quoted(capture / "stderr"));
  const int status = std::system(command.c_str());
  CliRun run{WIFEXITED(status) ? WEXITSTATUS(status) : -1, "", read_text(capture / "stderr")};
  fs::remove_all(capture);
  return run;
}

/// The names of the files in `dir`, sorted (temporary files included).
std::vector<std::string> files_in(const fs::path& dir) {
  std::vector<std::string> names;
  for (const fs::directory_entry& entry : fs::directory_iterator(dir)) names.push_back(entry.path().filename());
  std::sort(names.begin(), names.end());
  return names;
}

void write_text(const fs::path& file, const std::string& text) { std::ofstream(file) << text; }

/// Scenario 1 planned with --seed 7, once with progress and once quiet (each run once per test binary).
const CliRun& seeded_plan(bool quiet) {
  static const CliRun loud = run_cli("plan " + source("examples/paper-scenario-1.yaml") + " --seed 7");
  static const CliRun silent = run_cli("plan " + source("examples/paper-scenario-1.yaml") + " --seed 7 -q");
  return quiet ? silent : loud;
}

/// Metrics of `riskpath evaluate` on the given scenario and x1,x2,x3,x4,h.
json evaluated_metrics(const std::string& scenario, const std::string& params) {
  const CliRun run = run_cli("evaluate " + source(scenario) + " -q --params " + params);
  EXPECT_EQ(run.exit_code, 0) << run.err;
  return run.out_json().at("metrics");
}

double metric(const json& metrics, const char* key) { return metrics.at(key).get<double>(); }

/// Exit 1 with exactly one stderr line "riskpath: error: ..." containing `needle`, and no stdout.
void expect_one_line_error(const CliRun& run, const std::string& needle) {
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_TRUE(run.out.empty()) << run.out;
  const std::vector<std::string> lines = run.err_lines();
  ASSERT_EQ(lines.size(), 1u) << run.err;
  EXPECT_EQ(lines[0].rfind("riskpath: error: ", 0), 0u) << lines[0];
  EXPECT_NE(lines[0].find(needle), std::string::npos) << lines[0];
}

const std::string published_1 = "0.967,4.281,4.055,8.420,5.227";
const std::string published_2 = "0.5968,4.280,2.5176,7.5544,4.1640";

/// A published solution and the reference figures of docs/model.md §7 for it.
struct Reference {
  std::string center_scenario;  ///< the scenario with risk_distance: center
  std::string edge_scenario;    ///< the same with risk_distance: edge
  std::string params;           ///< x1,x2,x3,x4,h
  double length_m, max_curvature, max_heading_deg, min_distance_m, risk_center, risk_edge;
  double risk_tolerance;        ///< absolute
};

/// The published curve is feasible and matches every reference figure (geometry to 1e-4 relative).
void expect_reference(const Reference& ref) {
  const json center = evaluated_metrics(ref.center_scenario, ref.params);
  EXPECT_EQ(center.at("feasible"), true);
  EXPECT_NEAR(metric(center, "length_m"), ref.length_m, 1e-4 * ref.length_m);
  EXPECT_NEAR(metric(center, "max_curvature"), ref.max_curvature, 1e-4 * ref.max_curvature);
  EXPECT_NEAR(metric(center, "max_heading_deg"), ref.max_heading_deg, 1e-4 * ref.max_heading_deg);
  EXPECT_NEAR(metric(center, "min_distance_m"), ref.min_distance_m, 1e-4 * ref.min_distance_m);
  EXPECT_NEAR(metric(center, "risk"), ref.risk_center, ref.risk_tolerance);
  EXPECT_NEAR(metric(evaluated_metrics(ref.edge_scenario, ref.params), "risk"), ref.risk_edge, ref.risk_tolerance);
}

class CliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const ::testing::TestInfo* test = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fresh_temp_dir(fmt::format("{}-{}", test->test_suite_name(), test->name()));
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;  ///< this test's output directory
};

TEST_F(CliTest, PrintsVersion) {
  const CliRun run = run_cli("--version");
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_EQ(run.out.rfind("riskpath 0.", 0), 0u) << run.out;
}

TEST_F(CliTest, EachSubcommandHasHelp) {
  const CliRun plan = run_cli("plan --help");
  EXPECT_EQ(plan.exit_code, 0);
  EXPECT_NE(plan.out.find("--seed"), std::string::npos);
  const CliRun evaluate = run_cli("evaluate --help");
  EXPECT_EQ(evaluate.exit_code, 0);
  EXPECT_NE(evaluate.out.find("--params"), std::string::npos);
}

TEST_F(CliTest, ParseErrorsExitNonZero) {
  EXPECT_NE(run_cli("plan " + source("examples/paper-scenario-1.yaml") + " --no-such-option").exit_code, 0);
  EXPECT_NE(run_cli("").exit_code, 0);
  EXPECT_NE(run_cli("evaluate " + source("examples/paper-scenario-1.yaml")).exit_code, 0);  // no --params
}

TEST_F(CliTest, PlansPaperScenario1) {
  const CliRun& run = seeded_plan(false);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const json result = run.out_json();
  EXPECT_EQ(result.at("status"), "ok");
  EXPECT_EQ(result.at("metrics").at("feasible"), true);
  EXPECT_EQ(result.at("optimizer").at("seed"), 7);
  const std::vector<std::string> lines = run.err_lines();
  ASSERT_EQ(lines.size(), 2u) << run.err;  // start and summary
  EXPECT_EQ(lines[1].rfind("paper-scenario-1.yaml: planned, risk ", 0), 0u) << lines[1];
}

// Regression (issue #15): from the suite's start-state-021 (heading 38.2 deg at 11 m/s) the paper's
// family has no path, since its Q1 is parallel to the global path at the risk's abscissa (7.13 m)
// and turning parallel takes 20.3 m; `plan` said "no feasible path". The knot chain plans it, as
// `simulate` does.
TEST_F(CliTest, AStartHeadingThePapersFamilyCannotTurnInTimeIsPlannedByTheChain) {
  const CliRun run = run_cli("plan " + source("bench/suite/start-state-021.yaml"));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const json result = run.out_json();
  EXPECT_EQ(result.at("status"), "ok");
  EXPECT_TRUE(result.contains("chain")) << run.out;
  EXPECT_EQ(result.at("metrics").at("feasible"), true);
  EXPECT_NE(run.err.find("turns parallel in less than"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("planned by the knot chain"), std::string::npos) << run.err;
}

// From start-state-004 (21.6 deg into the risk at 14 m/s) the chain finds no path either: the
// paper's result stands, exit 2, its proof for the family and the chain's miss on one line.
TEST_F(CliTest, WhereTheChainFindsNoPathEitherThePapersResultStands) {
  const CliRun run = run_cli("plan " + source("bench/suite/start-state-004.yaml") + " -q");
  EXPECT_EQ(run.exit_code, 2) << run.err;
  EXPECT_EQ(run.out_json().at("status"), "infeasible");
  const std::vector<std::string> lines = run.err_lines();
  ASSERT_EQ(lines.size(), 1u) << run.err;
  EXPECT_NE(lines[0].find("turns parallel in less than"), std::string::npos) << lines[0];
  EXPECT_NE(lines[0].find("nor by the knot chain: "), std::string::npos) << lines[0];
}

TEST_F(CliTest, QuietPlanWritesNothingOnStderr) {
  const CliRun& run = seeded_plan(true);
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_EQ(run.err, "");
}

TEST_F(CliTest, SameSeedGivesTheSamePlan) {
  json first = seeded_plan(false).out_json();
  json second = seeded_plan(true).out_json();
  first.erase("runtime_ms");
  second.erase("runtime_ms");
  EXPECT_EQ(first.at("optimizer").at("history"), second.at("optimizer").at("history"));
  EXPECT_EQ(first.at("params"), second.at("params"));
  EXPECT_EQ(first.dump(), second.dump());
}

TEST_F(CliTest, EvaluatesPublishedScenario1) {
  expect_reference({"tests/data/cli-paper-scenario-1-center.yaml", "examples/paper-scenario-1.yaml", published_1,
                    23.3322, 0.29291, 44.834, 5.2270, 20.4684, 21.6041, 5e-5});  // risk to 4 decimals
}

TEST_F(CliTest, EvaluatesPublishedScenario2) {
  expect_reference({"tests/data/cli-paper-scenario-2-center.yaml", "examples/paper-scenario-2.yaml", published_2,
                    18.5985, 0.29518, 44.967, 8.8888, 15.3805, 16.2339, 15.3805e-4});
}

TEST_F(CliTest, EvaluateWritesFilesAndNothingOnStdout) {
  const CliRun run = run_cli(fmt::format("evaluate {} --params {} --spacing 0.5 --out {} --csv {}",
                                         source("examples/paper-scenario-1.yaml"), published_1,
                                         quoted(dir_ / "result.json"), quoted(dir_ / "waypoints.csv")));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(run.out, "");
  const json result = json::parse(read_text(dir_ / "result.json"));
  const std::vector<std::string> csv = lines_of(read_text(dir_ / "waypoints.csv"));
  ASSERT_FALSE(csv.empty());
  EXPECT_EQ(csv[0], "s,x,y,heading_deg,curvature");
  EXPECT_EQ(csv.size() - 1, result.at("waypoints").size());
}

TEST_F(CliTest, InfeasiblePlanExitsTwoWithoutAPath) {
  const fs::path csv = dir_ / "waypoints.csv";
  const CliRun run = run_cli("plan " + source("tests/data/cli-narrow-corridor.yaml") + " -q --csv " + quoted(csv));
  EXPECT_EQ(run.exit_code, 2) << run.err;
  const json result = run.out_json();
  EXPECT_EQ(result.at("status"), "infeasible");
  EXPECT_FALSE(result.at("reasons").empty());
  for (const char* key : {"waypoints", "control_points", "params", "metrics"}) EXPECT_FALSE(result.contains(key)) << key;
  // The closest candidate: within the 0.5 m corridor the path crosses x = 10 at |y| <= 0.5, so it
  // comes at most 0.5 m from the risk centre, 2.2 m short of the vehicle radius; the search gets
  // close to that best.
  const json& closest = result.at("closest");
  EXPECT_EQ(closest.at("params").size(), 5u);
  const double distance = closest.at("metrics").at("min_distance_m");
  EXPECT_LE(distance, 0.5 + 1e-9);
  EXPECT_GT(distance, 0.45);
  bool clearance_reported = false;
  for (const json& v : closest.at("metrics").at("violations"))
    clearance_reported = clearance_reported || v.at("limit") == "min_distance";
  EXPECT_TRUE(clearance_reported);
  const std::vector<std::string> lines = run.err_lines();
  ASSERT_EQ(lines.size(), 1u) << run.err;
  // No h within the corridor clears the circle: the planner says so, proven, with the numbers.
  const std::string argument = result.at("argument");
  EXPECT_EQ(argument.rfind("proven: P5 = (x_risk, h) lies on every path", 0), 0u) << argument;
  EXPECT_NE(argument.find("every h the corridor allows, [-0.5, 0.5] m, is inside it"), std::string::npos) << argument;
  EXPECT_EQ(lines[0].rfind("riskpath: no feasible path (" + argument + "); the closest candidate found misses by: ", 0), 0u)
      << lines[0];
  EXPECT_NE(lines[0].find(" m short)"), std::string::npos) << lines[0];
  EXPECT_NE(lines[0].find("--csv"), std::string::npos) << lines[0];
  EXPECT_FALSE(fs::exists(csv));
}

TEST_F(CliTest, BadScenarioIsOneLineNamingTheKey) {
  expect_one_line_error(run_cli("plan " + source("tests/data/cli-bad-speed.yaml")), "speed_mps");
  expect_one_line_error(run_cli("plan " + source("tests/data/cli-misspelt-key.yaml")), "peek");
  expect_one_line_error(run_cli("plan " + quoted(dir_ / "no-such-scenario.yaml")), "no-such-scenario.yaml");
}

TEST_F(CliTest, OutInAMissingDirectoryCreatesNothing) {
  const fs::path out = dir_ / "missing" / "result.json";
  expect_one_line_error(run_cli(fmt::format("evaluate {} --params {} --out {}",
                                            source("examples/paper-scenario-1.yaml"), published_1, quoted(out))),
                        "cannot write");
  EXPECT_TRUE(fs::is_empty(dir_));
}

TEST_F(CliTest, TestVehiclePlansWithGeoJson) {
  const fs::path out = dir_ / "result.json";
  const fs::path geojson = dir_ / "path.geojson";
  const CliRun run = run_cli(fmt::format("plan {} -q --out {} --geojson {}", source("examples/test-vehicle.yaml"),
                                         quoted(out), quoted(geojson)));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(run.out, "");
  const json result = json::parse(read_text(out));
  EXPECT_EQ(result.at("status"), "ok");
  EXPECT_EQ(result.at("frame").at("type"), "geodetic");
  EXPECT_EQ(result.at("control_points_geodetic").size(), 11u);
  riskpath::testing::expect_valid_geojson(json::parse(read_text(geojson)));
}

TEST_F(CliTest, FrameScenarioGivesWaypointsInTheScenariosFrame) {
  // A start at (100, 50) with the global path heading 90 deg (issue #17): the waypoints start
  // there with yaw pi/2, carry time and speed, and the CSV says the same.
  const fs::path scenario = dir_ / "north.yaml";
  write_text(scenario, "start: [100, 50]\nheading_deg: 90\nrisks: [{position: [100, 60], peak: 1, decay: 0.02}]\n"
                       "vehicle: {wheelbase_m: 3, max_lateral_accel_g: 0.4, speed_mps: 4, radius_m: 2.7}\n");
  const fs::path csv = dir_ / "w.csv";
  const CliRun run = run_cli(fmt::format("plan {} -q --frame scenario --spacing 1 --csv {}", quoted(scenario), quoted(csv)));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const json result = run.out_json();
  EXPECT_EQ(result.at("waypoints_frame"), "scenario");
  const json& first = result.at("waypoints").at(0);
  EXPECT_NEAR(first.at("x").get<double>(), 100.0, 1e-12);
  EXPECT_NEAR(first.at("y").get<double>(), 50.0, 1e-12);
  EXPECT_NEAR(first.at("yaw_rad").get<double>(), std::numbers::pi / 2, 1e-12);
  const json& second = result.at("waypoints").at(1);
  EXPECT_DOUBLE_EQ(second.at("t_s").get<double>(), second.at("s").get<double>() / 4.0);
  EXPECT_EQ(second.at("speed_mps"), 4.0);
  EXPECT_EQ(lines_of(read_text(csv)).at(0), "s,x,y,yaw_rad,curvature,t_s,speed_mps");
  // The path frame stays the default, with its keys.
  const json plain = run_cli(fmt::format("plan {} -q --spacing 1", quoted(scenario))).out_json();
  EXPECT_EQ(plain.at("waypoints_frame"), "path");
  EXPECT_TRUE(plain.at("waypoints").at(0).contains("heading_deg"));
  EXPECT_NEAR(plain.at("waypoints").at(1).at("x").get<double>(), second.at("y").get<double>() - 50.0, 1e-9);
}

TEST_F(CliTest, RosPathHasUnitQuaternionsAndIncreasingStamps) {
  const fs::path ros = dir_ / "path.ros.json";
  const CliRun run = run_cli(fmt::format("plan {} -q --ros-path {} --ros-frame-id odom",
                                         source("examples/paper-scenario-1.yaml"), quoted(ros)));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const json path = json::parse(read_text(ros));
  EXPECT_EQ(path.at("header").at("frame_id"), "odom");
  const json& poses = path.at("poses");
  ASSERT_GT(poses.size(), 100u);
  double last = -1.0;
  for (const json& p : poses) {
    const json& q = p.at("pose").at("orientation");
    double norm2 = 0.0;
    for (const char* c : {"x", "y", "z", "w"}) norm2 += q.at(c).get<double>() * q.at(c).get<double>();
    const double norm = std::sqrt(norm2);
    EXPECT_NEAR(norm, 1.0, 1e-12);
    const json& stamp = p.at("header").at("stamp");
    const double t = stamp.at("sec").get<double>() + 1e-9 * stamp.at("nanosec").get<double>();
    EXPECT_GT(t, last);
    last = t;
    EXPECT_EQ(p.at("header").at("frame_id"), "odom");
  }
}

TEST_F(CliTest, GeoJsonNeedsAGeodeticScenario) {
  const fs::path geojson = dir_ / "path.geojson";
  expect_one_line_error(run_cli(fmt::format("evaluate {} --params {} --geojson {}",
                                            source("examples/paper-scenario-1.yaml"), published_1, quoted(geojson))),
                        "--geojson");
  EXPECT_FALSE(fs::exists(geojson));
}

TEST_F(CliTest, ParamsMustBeFiveFiniteNumbers) {
  const std::string evaluate = "evaluate " + source("examples/paper-scenario-1.yaml") + " --params ";
  expect_one_line_error(run_cli(evaluate + "1,2,3,4"), "got 4");
  expect_one_line_error(run_cli(evaluate + "1,2,abc,4,5"), "x3");
  expect_one_line_error(run_cli(evaluate + "1,2,3,4,inf"), "h");
}

TEST_F(CliTest, SpacingMustBePositiveAndFinite) {
  const std::string evaluate = "evaluate " + source("examples/paper-scenario-1.yaml") + " --params " + published_1;
  expect_one_line_error(run_cli(evaluate + " --spacing 0"), "--spacing");
  expect_one_line_error(run_cli(evaluate + " --spacing nan"), "--spacing");
}

// Issue #13, files lost or replaced: every output is checked before any work, staged, and
// committed only when all are ready; nothing but a regular file is ever replaced.

TEST_F(CliTest, OutputNamingADeviceOrAFifoIsRefusedAndLeftAlone) {
  const std::string evaluate = "evaluate " + source("examples/paper-scenario-1.yaml") + " -q --params " + published_1;
  expect_one_line_error(run_cli(evaluate + " --out /dev/null"), "/dev/null: cannot write: a character device");
  const fs::path fifo = dir_ / "fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  expect_one_line_error(run_cli(evaluate + " --csv " + quoted(fifo)), "a FIFO");
  EXPECT_TRUE(fs::is_fifo(fifo));
  const fs::path dangling = dir_ / "dangling.json";
  fs::create_symlink(dir_ / "nowhere" / "x.json", dangling);
  expect_one_line_error(run_cli(evaluate + " --out " + quoted(dangling)), "a symbolic link that leads nowhere");
  EXPECT_EQ(files_in(dir_), (std::vector<std::string>{"dangling.json", "fifo"}));
  // /dev/stdout on a pipe: a link to "pipe:[N]", which has no path (it read as a dangling link).
  const CliRun piped = run_shell("{cli} " + evaluate + " --out /dev/stdout | cat > /dev/null");
  EXPECT_NE(piped.err.find("/dev/stdout: cannot write: a symbolic link to a FIFO"), std::string::npos) << piped.err;
}

TEST_F(CliTest, OutputThroughASymlinkReplacesItsTargetAndKeepsTheLinkAndTheMode) {
  const fs::path target = dir_ / "target.json";
  const fs::path link = dir_ / "link.json";
  write_text(target, "old");
  ASSERT_EQ(::chmod(target.c_str(), 0600), 0);
  fs::create_symlink(target, link);
  const CliRun run = run_cli("evaluate " + source("examples/paper-scenario-1.yaml") + " -q --params " + published_1 +
                             " --out " + quoted(link));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_EQ(json::parse(read_text(target)).at("status"), "ok");
  EXPECT_EQ(fs::status(target).permissions() & fs::perms::mask, fs::perms::owner_read | fs::perms::owner_write);
  EXPECT_EQ(files_in(dir_), (std::vector<std::string>{"link.json", "target.json"}));
}

TEST_F(CliTest, TwoOutputsNamingOneFileAreRefused) {
  const std::string evaluate = "evaluate " + source("examples/paper-scenario-1.yaml") + " -q --params " + published_1;
  const fs::path f = dir_ / "f";
  expect_one_line_error(run_cli(fmt::format("{} --out {} --csv {}", evaluate, quoted(f), quoted(f))),
                        "--out names the same file");
  expect_one_line_error(run_cli(fmt::format("{} --out {} --plot {}", evaluate, quoted(dir_ / "r.png"), quoted(dir_ / "r.png"))),
                        "same file");
  write_text(f, "f");
  fs::create_symlink(f, dir_ / "alias");  // a link to where --out goes is the same file
  expect_one_line_error(run_cli(fmt::format("{} --out {} --geojson {}", evaluate, quoted(f), quoted(dir_ / "alias"))),
                        "same file");
  expect_one_line_error(run_cli(fmt::format("{} --csv - --geojson -", evaluate)), "stdout already carries");
  EXPECT_EQ(files_in(dir_), (std::vector<std::string>{"alias", "f"}));
  EXPECT_EQ(read_text(f), "f");
}

TEST_F(CliTest, OutputNamingTheInputIsRefused) {
  const fs::path scenario = dir_ / "s.yaml";
  fs::copy_file(fs::path(RISKPATH_SOURCE_DIR) / "examples/paper-scenario-1.yaml", scenario);
  const std::string text = read_text(scenario);
  expect_one_line_error(run_cli(fmt::format("plan {} -q --out {}", quoted(scenario), quoted(scenario))), "is the input");
  const fs::path x = dir_ / "x.png";  // a result JSON named .png: `plot x.png` would draw over it
  write_text(x, "{}");
  expect_one_line_error(run_cli("plot " + quoted(x)), "is the input");
  EXPECT_EQ(read_text(scenario), text);
  EXPECT_EQ(read_text(x), "{}");
}

TEST_F(CliTest, FailingRunChangesNothing) {
  const fs::path old = dir_ / "old.json";
  write_text(old, "old");
  expect_one_line_error(run_cli(fmt::format("plan {} -q --out {} --csv {}", source("examples/paper-scenario-1.yaml"),
                                            quoted(old), quoted(dir_ / "nodir" / "w.csv"))),
                        "no such folder");
  EXPECT_EQ(read_text(old), "old");
  // The figure fails after the JSON and CSV are ready: neither is written.
  const CliRun run = run_cli(fmt::format("evaluate {} -q --params {} --out {} --csv {} --plot {}",
                                         source("examples/paper-scenario-1.yaml"), published_1, quoted(old),
                                         quoted(dir_ / "w.csv"), quoted(dir_ / "f.png")),
                             "RISKPATH_PYTHON=/bin/false ");
  EXPECT_EQ(run.exit_code, 1) << run.err;
  EXPECT_EQ(read_text(old), "old");
  EXPECT_EQ(files_in(dir_), std::vector<std::string>{"old.json"});  // no CSV, no figure, no temporary file
}

TEST_F(CliTest, OutputWithHardLinksIsRefusedAndLeftWhole) {
  const fs::path file = dir_ / "f.json";
  const fs::path other = dir_ / "other-name.json";
  write_text(file, "old");
  fs::create_hard_link(file, other);
  expect_one_line_error(run_cli("evaluate " + source("examples/paper-scenario-1.yaml") + " -q --params " + published_1 +
                                " --out " + quoted(other)),
                        other.string() + ": cannot write: a file with 2 names (hard links)");
  EXPECT_EQ(fs::hard_link_count(file), 2u);
  EXPECT_EQ(read_text(file), "old");
  EXPECT_EQ(files_in(dir_), (std::vector<std::string>{"f.json", "other-name.json"}));
}

/// A stand-in for the plot script's interpreter that draws nothing and, once the run's other
/// outputs are staged, puts a folder where the figure `figure_name` is to go: its rename fails.
fs::path plotter_that_blocks_the_figure(const fs::path& dir, const std::string& figure_name) {
  const fs::path script = dir / "blocking-python";
  write_text(script, "#!/bin/sh\n# argv: SCRIPT JSON --out STAGED_FIGURE --in-place ...\necho figure > \"$4\"\nmkdir \"$(dirname \"$4\")/" +
                         figure_name + "\"\n");
  fs::permissions(script, fs::perms::owner_all);
  return script;
}

TEST_F(CliTest, RenameFailureAfterStagingRollsBackAndWritesNoStdout) {
  const fs::path out = dir_ / "out";
  fs::create_directories(out);
  write_text(out / "w.csv", "old");
  // The JSON goes to stdout, the CSV is committed first, then the figure's rename fails.
  const CliRun run = run_cli(fmt::format("plan {} -q --csv {} --plot {}", source("examples/paper-scenario-1.yaml"),
                                         quoted(out / "w.csv"), quoted(out / "f.png")),
                             "RISKPATH_PYTHON=" + quoted(plotter_that_blocks_the_figure(dir_, "f.png")) + " ");
  expect_one_line_error(run, (out / "f.png").string() + ": cannot write: Is a directory");
  EXPECT_EQ(read_text(out / "w.csv"), "old");  // put back
  EXPECT_EQ(files_in(out), (std::vector<std::string>{"f.png", "w.csv"}));  // no temporary or backup left
}

TEST_F(CliTest, StdoutFailureAfterTheFilesPutThemBack) {
  write_text(dir_ / "w.csv", "old");
  const CliRun run = run_shell(fmt::format("{{cli}} plan {} -q --csv {} --geojson {} > /dev/full",
                                           source("examples/test-vehicle.yaml"), quoted(dir_ / "w.csv"),
                                           quoted(dir_ / "new.geojson")));
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.err_lines(), std::vector<std::string>{"riskpath: error: stdout: cannot write: No space left on device"});
  EXPECT_EQ(read_text(dir_ / "w.csv"), "old");
  EXPECT_EQ(files_in(dir_), std::vector<std::string>{"w.csv"});  // the new GeoJSON removed again
}

TEST_F(CliTest, InfeasibleRerunRemovesTheStaleCsv) {
  const fs::path csv = dir_ / "w.csv";
  const fs::path out = dir_ / "r.json";
  ASSERT_EQ(run_cli(fmt::format("evaluate {} -q --params {} --out {} --csv {}", source("examples/paper-scenario-1.yaml"),
                                published_1, quoted(out), quoted(csv)))
                .exit_code,
            0);
  ASSERT_TRUE(fs::exists(csv));
  const CliRun run = run_cli(fmt::format("plan {} -q --out {} --csv {}", source("tests/data/cli-narrow-corridor.yaml"),
                                         quoted(out), quoted(csv)));
  EXPECT_EQ(run.exit_code, 2) << run.err;
  EXPECT_EQ(json::parse(read_text(out)).at("status"), "infeasible");
  EXPECT_FALSE(fs::exists(csv));  // no waypoints of the earlier path beside the new result
}

TEST_F(CliTest, BatchRefusesCollidingResultNamesBeforePlanning) {
  const fs::path in = dir_ / "in";
  fs::create_directories(in);
  for (const char* name : {"dup.yaml", "dup.yml", "dup.json"})
    fs::copy_file(fs::path(RISKPATH_SOURCE_DIR) / "examples/paper-scenario-1.yaml", in / name);
  expect_one_line_error(run_cli(fmt::format("plan {} -q --out-dir {}", quoted(in), quoted(dir_ / "out"))),
                        "would both write dup.json");
  EXPECT_FALSE(fs::exists(dir_ / "out"));
}

TEST_F(CliTest, BatchRefusesTheInputFolderAsOutDir) {
  const fs::path in = dir_ / "in";
  fs::create_directories(in);
  fs::copy_file(fs::path(RISKPATH_SOURCE_DIR) / "examples/paper-scenario-1.yaml", in / "a.json");
  const std::string text = read_text(in / "a.json");
  expect_one_line_error(run_cli(fmt::format("plan {} -q --out-dir {}", quoted(in), quoted(in))), "is the folder of the input");
  EXPECT_EQ(read_text(in / "a.json"), text);
}

TEST_F(CliTest, BatchReportsSkippedEntries) {
  const fs::path in = dir_ / "in";
  fs::create_directories(in / "folder.yaml");
  fs::copy_file(fs::path(RISKPATH_SOURCE_DIR) / "examples/paper-scenario-1.yaml", in / "a.yaml");
  fs::create_symlink(in / "nowhere.yaml", in / "gone.yaml");
  const CliRun run = run_cli(fmt::format("plan {} -q --out-dir {}", quoted(in), quoted(dir_ / "out")));
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.err_lines(), (std::vector<std::string>{"folder.yaml: skipped: a folder",
                                                       "gone.yaml: skipped: a link that leads nowhere"}));
  EXPECT_EQ(files_in(dir_ / "out"), std::vector<std::string>{"a.json"});
}

TEST_F(CliTest, SingleScenarioWithOutDirIsAnError) {
  expect_one_line_error(run_cli(fmt::format("plan {} -q --out-dir {}", source("examples/paper-scenario-1.yaml"),
                                            quoted(dir_ / "out"))),
                        "--out-dir is for a batch");
  EXPECT_TRUE(files_in(dir_).empty());
}

TEST_F(CliTest, SingleScenarioWithThreadsIsAnError) {
  expect_one_line_error(run_cli("plan " + source("examples/paper-scenario-1.yaml") + " -q --threads 3"),
                        "--threads is for a batch");
}

TEST_F(CliTest, EmptyOutputFileNameIsAUsageError) {
  // `--out "$UNSET"` read as no --out: the result went to stdout, exit 0, and no file was written.
  const std::string plan = "plan " + source("examples/paper-scenario-1.yaml") + " -q";
  for (const char* option : {"--out", "--csv", "--plot"})
    expect_one_line_error(run_cli(plan + " " + option + " ''"), std::string(option) + ": expected a file name, got an empty one");
  expect_one_line_error(run_cli("plan " + source("examples") + " -q --out-dir ''"), "--out-dir: expected a file name");
  expect_one_line_error(run_cli("simulate " + source("examples/paper-scenario-1.yaml") + " -q --csv ''"), "--csv: expected a file name");
  EXPECT_TRUE(files_in(dir_).empty());
}

TEST_F(CliTest, SigtermDuringAFigureLeavesNoTemporaryFiles) {
  const fs::path slow = dir_ / "slow-python";
  write_text(slow, "#!/bin/sh\nexec sleep 30\n");
  fs::permissions(slow, fs::perms::owner_all);
  const fs::path out = dir_ / "out";
  const fs::path tmp = dir_ / "tmp";  // where the figure's JSON is staged
  fs::create_directories(out);
  fs::create_directories(tmp);
  const CliRun run = run_shell(fmt::format(
      "TMPDIR={} RISKPATH_PYTHON={} {{cli}} evaluate {} -q --params {} --out {} --plot {} & pid=$!; sleep 1; kill -TERM $pid; "
      "wait $pid; exit $?",
      quoted(tmp), quoted(slow), source("examples/paper-scenario-1.yaml"), published_1, quoted(out / "r.json"),
      quoted(out / "f.png")));
  EXPECT_EQ(run.exit_code, 128 + SIGTERM) << run.err;
  EXPECT_TRUE(files_in(out).empty());  // neither the staged JSON nor the staged figure
  EXPECT_TRUE(files_in(tmp).empty());  // nor the figure's input
}

TEST_F(CliTest, SigtermWhileStdoutIsBlockedPutsTheFilesBack) {
  write_text(dir_ / "w.csv", "old");
  const fs::path fifo = dir_ / "stdout";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  // 370 kB of JSON into a pipe that holds 64 kB: the files are committed, then stdout blocks. The
  // first byte read proves it has begun; SIGTERM then must put w.csv back.
  const CliRun run = run_shell(fmt::format(
      "{{cli}} plan {} -q --spacing 0.01 --csv {} > {} & pid=$!; exec 3< {}; head -c 1 <&3 > /dev/null; kill -TERM $pid; "
      "wait $pid; status=$?; exec 3<&-; exit $status",
      source("examples/paper-scenario-1.yaml"), quoted(dir_ / "w.csv"), quoted(fifo), quoted(fifo)));
  EXPECT_EQ(run.exit_code, 128 + SIGTERM) << run.err;
  EXPECT_EQ(read_text(dir_ / "w.csv"), "old");
  EXPECT_EQ(files_in(dir_), (std::vector<std::string>{"stdout", "w.csv"}));  // no backup left
}

TEST_F(CliTest, StdoutFullOrClosedIsAnError) {
  const std::string plan = "{cli} plan " + source("examples/paper-scenario-1.yaml") + " -q";
  for (const std::string& redirect : {std::string(" > /dev/full"), std::string(" >&-")}) {
    const CliRun run = run_shell(plan + redirect);
    EXPECT_EQ(run.exit_code, 1) << redirect;
    const std::vector<std::string> lines = run.err_lines();
    ASSERT_EQ(lines.size(), 1u) << run.err;
    EXPECT_EQ(lines[0].rfind("riskpath: error: stdout: cannot write: ", 0), 0u) << lines[0];
  }
}

// Issue #13, unbounded work: inputs, simulate, compare, bench and the waypoints are capped.

/// Scenario 1 with `extra` appended (simulation keys and the like), written to dir/name.
fs::path scenario_with(const fs::path& dir, const std::string& extra, const std::string& name = "s.yaml") {
  const fs::path file = dir / name;
  write_text(file, read_text(fs::path(RISKPATH_SOURCE_DIR) / "examples/paper-scenario-1.yaml") + "\n" + extra + "\n");
  return file;
}

/// riskpath-compare is built (not with -DRISKPATH_WITH_COMPARE=OFF).
bool have_compare() { return fs::exists(fs::path(RISKPATH_CLI).parent_path() / "riskpath-compare"); }

TEST_F(CliTest, ScenarioLargerThanTheCapIsRefused) {
  expect_one_line_error(run_cli("plan /dev/zero"), "larger than 1 MiB");
  const fs::path big = dir_ / "big.yaml";
  write_text(big, read_text(fs::path(RISKPATH_SOURCE_DIR) / "examples/paper-scenario-1.yaml") + std::string(1 << 21, ' '));
  expect_one_line_error(run_cli("plan " + quoted(big)), "larger than 1 MiB");
}

TEST_F(CliTest, SimulateIsBounded) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"simulation: {dt_s: 1e-9}", "simulation.duration_s"},
      {"simulation: {duration_s: 1e9}", "simulation.duration_s"},
      {"simulation: {run_out_m: 1e300}", "simulation.run_out_m"},
      {"simulation: {start_before_m: 1e300}", "simulation.start_before_m"},
      {"simulation: {lookahead_m: 1e300}", "simulation.lookahead_m"}};
  for (const auto& [extra, field] : cases)
    expect_one_line_error(run_cli("simulate -q " + quoted(scenario_with(dir_, extra))), field);
  std::string updates = "risk_updates:\n";
  for (int i = 0; i <= 1000; ++i) updates += fmt::format("  - {{t_s: {}, position: [10, 0]}}\n", i);
  expect_one_line_error(run_cli("simulate -q " + quoted(scenario_with(dir_, updates))), "risk_updates: 1001 given, at most 1000");
}

TEST_F(CliTest, CompareAndBenchAreBounded) {
  if (!have_compare()) GTEST_SKIP() << "built without riskpath-compare";
  const std::string compare = "compare " + source("examples/paper-scenario-1.yaml") + " -q";
  expect_one_line_error(run_cli(compare + " --evaluations 2e8"), "--evaluations");
  expect_one_line_error(run_cli(compare + " --threads 4294967295"), "--threads");
  expect_one_line_error(run_cli(compare + " --runs 1000"), "at most 1e+06 per run and 1e+08 in all");
  expect_one_line_error(run_cli("bench " + source("examples/paper-scenario-1.yaml") + " --runs 1e6"), "--runs");
  for (const char* best : {"nan", "inf", "-1"})
    expect_one_line_error(run_cli(compare + " --best-known=" + best), "--best-known");
  expect_one_line_error(run_cli("plan " + source("examples") + " -q --out-dir " + quoted(dir_ / "o") + " --threads 4294967295"),
                        "--threads");
}

TEST_F(CliTest, CompareBudgetAnAlgorithmCannotSpendFailsBeforeTheFirstRun) {
  if (!have_compare()) GTEST_SKIP() << "built without riskpath-compare";
  // Not quiet: no progress line may come before the error (fast needs 983 evaluations).
  expect_one_line_error(run_cli("compare " + source("examples/paper-scenario-1.yaml") +
                                " --evaluations 150 --runs 2 --best-known 19.66"),
                        "--evaluations: evaluation budget 150 too small for fast: needs at least 983");
  expect_one_line_error(run_cli("compare " + source("examples/paper-scenario-1.yaml") +
                                " --evaluations 50 --algorithms cmaes,xnes"),
                        "too few for the best-known value");
}

TEST_F(CliTest, BenchChecksItsOutputBeforeAnyWork) {
  if (!have_compare()) GTEST_SKIP() << "built without riskpath-compare";
  const fs::path scenario = dir_ / "s.yaml";
  fs::copy_file(fs::path(RISKPATH_SOURCE_DIR) / "examples/paper-scenario-1.yaml", scenario);
  const std::string text = read_text(scenario);
  expect_one_line_error(run_cli(fmt::format("bench {} -q --out {}", quoted(scenario), quoted(scenario))), "is the input");
  expect_one_line_error(run_cli(fmt::format("bench {} -q --out {}", quoted(scenario), quoted(dir_ / "nodir" / "b.json"))),
                        "no such folder");
  expect_one_line_error(run_cli(fmt::format("bench {} -q --out -", quoted(scenario))), "stdout already carries the table");
  expect_one_line_error(run_cli(fmt::format("bench --suite {} --refresh-best-known -q --out {}", quoted(dir_),
                                            quoted(dir_ / "b.json"))),
                        "--refresh-best-known writes the best-known file");
  EXPECT_EQ(read_text(scenario), text);
  EXPECT_EQ(files_in(dir_), std::vector<std::string>{"s.yaml"});
}

TEST_F(CliTest, WaypointsAreCapped) {
  expect_one_line_error(run_cli("evaluate " + source("examples/paper-scenario-1.yaml") + " -q --params " + published_1 +
                                " --spacing 1e-5"),
                        "--spacing = 1e-05 m: a 23.3");
}

TEST_F(CliTest, HugeValueIsCutInTheErrorLine) {
  const fs::path file = scenario_with(dir_, "");
  std::string text = read_text(file);
  text.replace(text.find("peak: 1.0"), 9, "peak: \"" + std::string(900'000, '7')  /* under the 1 MiB cap */ + "\"");
  write_text(file, text);
  CliRun run = run_cli("plan " + quoted(file));
  expect_one_line_error(run, "risks[0].peak: expected a number, got the string \"7777");
  EXPECT_LT(run.err.size(), 500u);
  run = run_cli("plan " + source("examples/paper-scenario-1.yaml") + " --seed " + std::string(100'000, 'x'));
  expect_one_line_error(run, "--seed");
  EXPECT_LT(run.err.size(), 500u);
}

// Issue #13, exit codes and messages.

TEST_F(CliTest, UsageErrorsExitOneWithOneLineAndAHint) {
  const std::string scenario = source("examples/paper-scenario-1.yaml");
  for (const std::string& args : std::vector<std::string>{"plan " + scenario + " --no-such-option", "evaluate " + scenario, "plan " + scenario + " --seed abc",
                                  "plan " + scenario + " --algorithm best", "foo", std::string()}) {
    const CliRun run = run_cli(args);
    expect_one_line_error(run, "--help");
  }
  expect_one_line_error(run_cli("foo"), "unknown command 'foo'");
  expect_one_line_error(run_cli(""), "no command given (commands: plan, evaluate");
}

TEST_F(CliTest, SecondDocumentOrTrailingGarbageIsRefused) {
  expect_one_line_error(run_cli("plan " + quoted(scenario_with(dir_, "---\ngarbage"))), "more than one document");
  const fs::path json = dir_ / "s.json";
  write_text(json, read_text(fs::path(RISKPATH_SOURCE_DIR) / "fuzz/corpus/scenario/paper-scenario-1.json") + " garbage");
  expect_one_line_error(run_cli("plan " + quoted(json)), "more than one document");
}

TEST_F(CliTest, YamlTagsAreRefused) {
  const fs::path file = scenario_with(dir_, "");
  std::string text = read_text(file);
  text.replace(text.find("speed_mps: 4.0"), 14, "speed_mps: !!str 4.0");
  write_text(file, text);
  expect_one_line_error(run_cli("plan " + quoted(file)), "vehicle.speed_mps: YAML tags are not read");
  expect_one_line_error(run_cli("plan " + quoted(scenario_with(dir_, "sensor: !!python/object/apply:os.system [ls]"))),
                        "sensor: YAML tags are not read");
}

TEST_F(CliTest, NegativeSeedAndNonFiniteNumbersAreRefused) {
  const std::string plan = "plan " + source("examples/paper-scenario-1.yaml") + " -q";
  expect_one_line_error(run_cli(plan + " --seed -1"), "--seed: expected a whole number >= 0, got '-1'");
  expect_one_line_error(run_cli(plan + " --time-budget-ms nan"), "--time-budget-ms");
  expect_one_line_error(run_cli(plan + " --spacing inf"), "--spacing");
}

TEST_F(CliTest, HugeParamsNameTheField) {
  expect_one_line_error(run_cli("evaluate " + source("examples/paper-scenario-1.yaml") + " --params 1e308,1,1,1,1"),
                        "--params x1 = 1e+308: must be within");
}

TEST_F(CliTest, SimulateCutOffByDurationExitsTwo) {
  const fs::path out = dir_ / "trace.json";
  const CliRun run = run_cli(fmt::format("simulate {} --out {}", quoted(scenario_with(dir_, "simulation: {duration_s: 2}")),
                                         quoted(out)));
  EXPECT_EQ(run.exit_code, 2) << run.err;
  EXPECT_EQ(json::parse(read_text(out)).at("summary").at("outcome"), "cut_off");
  EXPECT_NE(run.err.find("cut off: simulation.duration_s = 2 s"), std::string::npos) << run.err;
  // -q silences progress, not why the run exits 2 (as plan's "no feasible path").
  const CliRun quiet = run_cli(fmt::format("simulate {} -q --out {}", quoted(scenario_with(dir_, "simulation: {duration_s: 2}")),
                                           quoted(out)));
  EXPECT_EQ(quiet.exit_code, 2);
  ASSERT_EQ(quiet.err_lines().size(), 1u) << quiet.err;
  EXPECT_NE(quiet.err.find("riskpath: s.yaml: cut_off;"), std::string::npos) << quiet.err;
}

TEST_F(CliTest, ContradictoryDmsIsRefused) {
  const fs::path file = dir_ / "west.yaml";
  std::string text = read_text(fs::path(RISKPATH_SOURCE_DIR) / "examples/test-vehicle.yaml");
  text.replace(text.find("108°16'08.02\\\"E\""), 17, "-108d16m08.02sW\"");
  write_text(file, text);
  expect_one_line_error(run_cli("plan " + quoted(file)), "both a sign and a hemisphere letter");
}

// Issue #16: several risks are planned by the chain planner, and every output follows.
TEST_F(CliTest, PlansPastTwoRisksAndWritesEveryOutput) {
  const fs::path out = dir_ / "two.json", csv = dir_ / "two.csv";
  const CliRun run = run_cli(fmt::format("plan {} -q --out {} --csv {} --spacing 0.02", source("examples/two-risks.yaml"),
                                         quoted(out), quoted(csv)));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const json j = json::parse(read_text(out));
  EXPECT_EQ(j.at("status"), "ok");
  EXPECT_FALSE(j.contains("risk"));
  ASSERT_EQ(j.at("risks").size(), 2u);
  EXPECT_EQ(j["risks"][0].at("radius_m").get<double>(), 3.5);  // the fire class's
  EXPECT_EQ(j["risks"][1].at("radius_m").get<double>(), 2.7);  // the vehicle's
  EXPECT_EQ(j.at("risk_distance"), "edge");
  ASSERT_EQ(j.at("chain").at("knots").size(), 4u);  // start, one per risk, the end
  ASSERT_EQ(j.at("control_points").size(), 3u);
  for (const json& segment : j["control_points"]) EXPECT_EQ(segment.size(), 6u);
  EXPECT_EQ(j.at("params").at("offsets_m").size(), 2u);
  EXPECT_EQ(j["params"].at("shapes").size(), 3u);
  EXPECT_EQ(j.at("metrics").at("feasible"), true);
  // Dense re-check of the waypoints (every 2 cm): clear of each keep-out circle, within k_max and
  // the heading limit, and back on the global path at the end.
  const double k_max = j.at("limits").at("max_curvature").get<double>();
  const double heading_deg = j["limits"].at("max_heading_deg").get<double>();
  const json& w = j.at("waypoints");
  ASSERT_GT(w.size(), 1000u);
  for (const json& p : w) {
    const double x = p.at("x").get<double>(), y = p.at("y").get<double>();
    for (const json& r : j["risks"]) {
      const double d = std::hypot(x - r["position"][0].get<double>(), y - r["position"][1].get<double>());
      EXPECT_GT(d, r["radius_m"].get<double>() - 1e-9) << x;
    }
    EXPECT_LE(std::abs(p.at("curvature").get<double>()), k_max * (1 + 1e-9)) << x;
    EXPECT_LE(std::abs(p.at("heading_deg").get<double>()), heading_deg + 1e-9) << x;
  }
  EXPECT_NEAR(w.back().at("y").get<double>(), 0.0, 1e-9);
  EXPECT_EQ(lines_of(read_text(csv)).size(), w.size() + 1);  // the header and one row per waypoint
  // The chain's genes on --params give back the same report.
  std::string genes;
  for (const json& h : j["params"]["offsets_m"]) genes += fmt::format("{},", h.get<double>());
  for (const json& shape : j["params"]["shapes"])
    for (const char* p : {"p1", "p2", "p3", "p4"}) genes += fmt::format("{},", shape.at(p).get<double>());
  genes += fmt::format("{}", j["params"].at("exit_length_m").get<double>());
  const CliRun again = run_cli(fmt::format("evaluate {} -q --params {}", source("examples/two-risks.yaml"), genes));
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_NEAR(again.out_json().at("metrics").at("risk").get<double>(), j["metrics"]["risk"].get<double>(), 1e-9);
}

TEST_F(CliTest, ChainParamsOfTheWrongCountNameWhatTheyAre) {
  expect_one_line_error(run_cli(fmt::format("evaluate {} --params 1,2,3,4,5", source("examples/two-risks.yaml"))),
                        "needs 15 comma-separated numbers (the 2 knots' offsets, each of the 3 segments' p1..p4, the exit length)");
}

TEST_F(CliTest, TheGaPlansPastOneRiskOnly) {
  expect_one_line_error(run_cli(fmt::format("plan {} --algorithm iga", source("examples/two-risks.yaml"))),
                        "the paper's GA plans past one risk");
}

TEST_F(CliTest, NoPathPastSeveralRisksCarriesTheClosestAndExitsTwo) {
  // The two risks of the example in a corridor of 1 m each side: no path clears both circles.
  const fs::path scenario = dir_ / "blocked.yaml";
  write_text(scenario, read_text(fs::path(RISKPATH_SOURCE_DIR) / "examples/two-risks.yaml") +
                           "corridor: {left_m: 1, right_m: 1}\n");
  const CliRun run = run_cli(fmt::format("plan {} -q", quoted(scenario)));
  EXPECT_EQ(run.exit_code, 2) << run.err;
  const json j = run.out_json();
  EXPECT_EQ(j.at("status"), "infeasible");
  EXPECT_EQ(j.at("closest").at("params").at("offsets_m").size(), 2u);
  EXPECT_EQ(j["closest"].at("metrics").at("feasible"), false);
  EXPECT_FALSE(j.contains("waypoints"));
  ASSERT_EQ(run.err_lines().size(), 1u) << run.err;
  EXPECT_NE(run.err.find("min distance to risks[0] "), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("its keep-out radius 3.5 m"), std::string::npos) << run.err;
  EXPECT_EQ(j["closest"]["metrics"].at("violations")[0].at("risk"), 0);
  // The fire's 3.5 m circle covers the 2 m corridor where the path passes it: proven.
  EXPECT_EQ(j.at("argument").get<std::string>().rfind("proven: the keep-out circle of risks[0]", 0), 0u) << j["argument"];
  EXPECT_NE(run.err.find("(proven: "), std::string::npos) << run.err;
}

// A hostile run found a class's radius_m refused for a one-risk scenario (the paper's planner keeps
// R_V): such a risk is now the chain's, its own keep-out radius honoured.
TEST_F(CliTest, OneRiskWithItsOwnRadiusIsPlannedByTheChain) {
  const fs::path scenario = dir_ / "one.yaml";
  write_text(scenario, "start: [0, 0]\nrisk_classes: {fire: {peak: 2, decay: 0.05, radius_m: 4}}\n"
                       "risks: [{position: [15, 1], class: fire}]\n"
                       "vehicle: {wheelbase_m: 3, max_lateral_accel_g: 0.4, speed_mps: 4, radius_m: 2.7}\n");
  const CliRun run = run_cli(fmt::format("plan {} -q --spacing 0.02", quoted(scenario)));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const json j = run.out_json();
  EXPECT_EQ(j.at("risks").at(0).at("radius_m").get<double>(), 4.0);
  EXPECT_EQ(j.at("chain").at("knots").size(), 3u);
  for (const json& p : j.at("waypoints"))
    EXPECT_GT(std::hypot(p.at("x").get<double>() - 15.0, p.at("y").get<double>() - 1.0), 4.0 - 1e-9);
  expect_one_line_error(run_cli(fmt::format("plan {} --algorithm iga", quoted(scenario))), "this scenario is planned by fast");
}

// Issue #16: a risk on a bend of a lon/lat road given as a GeoJSON file. Re-checked independently
// from the waypoints (every 5 cm): clearance, curvature from three points, the direction of
// travel against the road's direction from its own polyline, the corridor, back on the road.
TEST_F(CliTest, PlansAlongACurvedGeodeticRoad) {
  const fs::path out = dir_ / "bend.json", geojson = dir_ / "bend.geojson";
  const CliRun run = run_cli(fmt::format("plan {} -q --spacing 0.05 --out {} --geojson {}",
                                         source("examples/curved-road-geodetic.yaml"), quoted(out), quoted(geojson)));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const json j = json::parse(read_text(out));
  const json& road = j.at("global_path");
  ASSERT_GT(road.size(), 100u);
  const double k_max = j.at("limits").at("max_curvature").get<double>();
  const json& risk = j.at("risks").at(0);
  const double rx = risk["position"][0], ry = risk["position"][1], radius = risk["radius_m"];
  const json& w = j.at("waypoints");
  const auto at = [&](std::size_t i) { return std::array<double, 2>{w[i].at("x").get<double>(), w[i].at("y").get<double>()}; };
  double worst_heading_deg = 0.0, worst_k = 0.0;
  for (std::size_t i = 1; i + 1 < w.size(); ++i) {
    const auto a = at(i - 1), b = at(i), c = at(i + 1);
    EXPECT_GT(std::hypot(b[0] - rx, b[1] - ry), radius - 1e-9) << i;
    EXPECT_LE(std::abs(w[i].at("offset_m").get<double>()), 8.0 + 1e-9) << i;  // the corridor
    // Menger curvature of three neighbours.
    const double ab = std::hypot(b[0] - a[0], b[1] - a[1]), bc = std::hypot(c[0] - b[0], c[1] - b[1]);
    const double ac = std::hypot(c[0] - a[0], c[1] - a[1]);
    const double area2 = std::abs((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]));
    worst_k = std::max(worst_k, 2.0 * area2 / (ab * bc * ac));
    // The direction of travel against the road's at its nearest polyline point.
    std::size_t n = 1;
    double best = INFINITY;
    for (std::size_t r = 1; r + 1 < road.size(); ++r) {
      const double d = std::hypot(road[r][0].get<double>() - b[0], road[r][1].get<double>() - b[1]);
      if (d < best) best = d, n = r;
    }
    const double travel = std::atan2(c[1] - a[1], c[0] - a[0]);
    const double along = std::atan2(road[n + 1][1].get<double>() - road[n - 1][1].get<double>(),
                                    road[n + 1][0].get<double>() - road[n - 1][0].get<double>());
    worst_heading_deg = std::max(worst_heading_deg, std::abs(std::remainder(travel - along, 2 * std::numbers::pi)) * 180 / std::numbers::pi);
  }
  EXPECT_LE(worst_k, k_max * 1.01);
  EXPECT_LE(worst_heading_deg, 45.0 + 1.0);  // the road's direction from 1 m chords
  EXPECT_GT(worst_heading_deg, 5.0);          // it did leave the road
  EXPECT_NEAR(w.back().at("offset_m").get<double>(), 0.0, 1e-9);
  EXPECT_NEAR(w.back().at("road_s_m").get<double>(), j.at("chain").at("knots").back().at("x_m").get<double>(), 1e-9);
  // The GeoJSON: the road as the global path, in lon/lat.
  const json g = json::parse(read_text(geojson));
  const json& global_path = g.at("features")[1];
  EXPECT_EQ(global_path.at("properties").at("name"), "global_path");
  EXPECT_EQ(global_path.at("geometry").at("coordinates").size(), road.size());
  EXPECT_NEAR(global_path["geometry"]["coordinates"].back()[0].get<double>(), 108.2698754, 2e-6);  // the file's last point
}

TEST_F(CliTest, GlobalPathAndHeadingAreExclusive) {
  const fs::path scenario = dir_ / "both.yaml";
  write_text(scenario, read_text(fs::path(RISKPATH_SOURCE_DIR) / "examples/curved-road-geodetic.yaml") + "heading_deg: 0\n");
  expect_one_line_error(run_cli(fmt::format("plan {}", quoted(scenario))), "give either global_path");
}

}  // namespace
