// Figures: `riskpath plot`, `plan --plot` and the comparison sheet (tools/plot_result.py under
// /usr/bin/python3), run as separate processes. matplotlib missing makes these fail, never skip.

#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <ostream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "output_checks.hpp"

namespace {

using nlohmann::json;
namespace fs = std::filesystem;
using riskpath::testing::fresh_temp_dir;
using riskpath::testing::read_text;

std::string quoted(const fs::path& path) { return "'" + path.string() + "'"; }

/// A file of the source tree, quoted for the shell.
std::string source(const std::string& relative) { return quoted(fs::path(RISKPATH_SOURCE_DIR) / relative); }

const std::string published_1 = "0.967,4.281,4.055,8.420,5.227";
const std::string published_2 = "0.5968,4.280,2.5176,7.5544,4.1640";

struct CliRun {
  int exit_code = -1;
  std::string out;
  std::string err;
  std::vector<std::string> err_lines() const {
    std::vector<std::string> lines;
    std::istringstream in(err);
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    return lines;
  }
};

/// Runs `[env] riskpath <args>`, capturing stdout and stderr.
CliRun run_cli(const std::string& args, const std::string& env = {}) {
  static std::atomic<int> counter{0};
  const fs::path capture = fresh_temp_dir(fmt::format("plot-capture-{}", counter++));
  const std::string command = fmt::format("{} {} {} >{} 2>{}", env, quoted(RISKPATH_CLI), args,
                                          quoted(capture / "out"), quoted(capture / "err"));
  const int status = std::system(command.c_str());
  CliRun run{WIFEXITED(status) ? WEXITSTATUS(status) : -1, read_text(capture / "out"), read_text(capture / "err")};
  fs::remove_all(capture);
  return run;
}

/// Width and height from a PNG's IHDR chunk; {0, 0} if the file is not a PNG.
std::array<std::uint32_t, 2> png_size(const fs::path& file) {
  const std::string bytes = read_text(file);
  if (bytes.size() < 24 || bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") != 0 || bytes.compare(12, 4, "IHDR") != 0) {
    return {0, 0};
  }
  auto be32 = [&](std::size_t at) {
    std::uint32_t v = 0;
    for (std::size_t i = 0; i < 4; ++i) v = (v << 8) | static_cast<unsigned char>(bytes[at + i]);
    return v;
  };
  return {be32(16), be32(20)};
}

/// The figure is a 1200 x 900 PNG (12 x 9 in at 100 dpi).
void expect_figure(const fs::path& file) {
  ASSERT_TRUE(fs::exists(file)) << file;
  EXPECT_GT(fs::file_size(file), 10000u) << file;
  const std::array<std::uint32_t, 2> size = png_size(file);
  EXPECT_EQ(size[0], 1200u) << file;
  EXPECT_EQ(size[1], 900u) << file;
}

/// Exit 1 with exactly one stderr line "riskpath: error: ..." containing `needle`, no traceback.
void expect_one_line_error(const CliRun& run, const std::string& needle) {
  EXPECT_EQ(run.exit_code, 1);
  const std::vector<std::string> lines = run.err_lines();
  ASSERT_EQ(lines.size(), 1u) << run.err;
  EXPECT_EQ(lines[0].rfind("riskpath: error: ", 0), 0u) << lines[0];
  EXPECT_NE(lines[0].find(needle), std::string::npos) << lines[0];
  EXPECT_EQ(run.err.find("Traceback"), std::string::npos) << run.err;
}

/// The names of the files in `dir`.
std::vector<std::string> files_in(const fs::path& dir) {
  std::vector<std::string> names;
  for (const fs::directory_entry& entry : fs::directory_iterator(dir)) names.push_back(entry.path().filename());
  std::sort(names.begin(), names.end());
  return names;
}

class PlotTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const ::testing::TestInfo* test = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fresh_temp_dir(fmt::format("{}-{}", test->test_suite_name(), test->name()));
  }
  void TearDown() override { fs::remove_all(dir_); }

  /// `riskpath evaluate` of a published curve, its result JSON written to dir_/name.
  fs::path evaluated(const std::string& scenario, const std::string& params, const std::string& name) {
    const fs::path file = dir_ / name;
    const CliRun run = run_cli(fmt::format("evaluate {} -q --params {} --out {}", source(scenario), params, quoted(file)));
    EXPECT_EQ(run.exit_code, 0) << run.err;
    return file;
  }

  fs::path dir_;  ///< this test's output directory
};

TEST_F(PlotTest, PlotsScenario1PublishedCurve) {
  const fs::path result = evaluated("examples/paper-scenario-1.yaml", published_1, "scenario-1.json");
  const CliRun run = run_cli(fmt::format("plot {} -o {}", quoted(result), quoted(dir_ / "scenario-1.png")));
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_TRUE(run.out.empty()) << run.out;
  EXPECT_NE(run.err.find("wrote"), std::string::npos) << run.err;
  expect_figure(dir_ / "scenario-1.png");
  EXPECT_EQ(files_in(dir_), (std::vector<std::string>{"scenario-1.json", "scenario-1.png"}));  // no temp files
}

TEST_F(PlotTest, PlotsScenario2PublishedCurveQuietly) {
  const fs::path result = evaluated("examples/paper-scenario-2.yaml", published_2, "scenario-2.json");
  const CliRun run = run_cli(fmt::format("plot {} -q -o {}", quoted(result), quoted(dir_ / "scenario-2.png")));
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_TRUE(run.err.empty()) << run.err;
  expect_figure(dir_ / "scenario-2.png");
}

TEST_F(PlotTest, PlotsGeodeticTestVehiclePlan) {
  const fs::path result = dir_ / "test-vehicle.json";
  const CliRun plan = run_cli(fmt::format("plan {} -q --out {}", source("examples/test-vehicle.yaml"), quoted(result)));
  ASSERT_EQ(plan.exit_code, 0) << plan.err;
  const CliRun run = run_cli(fmt::format("plot {} -q", quoted(result)));
  EXPECT_EQ(run.exit_code, 0) << run.err;
  expect_figure(dir_ / "test-vehicle.png");  // default: the JSON's name with .png
}

TEST_F(PlotTest, SvgAndPdfByExtension) {
  const fs::path result = evaluated("examples/paper-scenario-1.yaml", published_1, "scenario-1.json");
  ASSERT_EQ(run_cli(fmt::format("plot {} -q -o {}", quoted(result), quoted(dir_ / "figure.svg"))).exit_code, 0);
  ASSERT_EQ(run_cli(fmt::format("plot {} -q -o {}", quoted(result), quoted(dir_ / "figure.pdf"))).exit_code, 0);
  EXPECT_NE(read_text(dir_ / "figure.svg").find("<svg"), std::string::npos);
  EXPECT_EQ(read_text(dir_ / "figure.pdf").rfind("%PDF", 0), 0u);
}

TEST_F(PlotTest, PlanPlotWritesTheJsonToStdoutAndTheFigure) {
  const CliRun run = run_cli(fmt::format("plan {} -q --plot {}", source("examples/paper-scenario-1.yaml"),
                                      quoted(dir_ / "plan.png")));
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(json::parse(run.out).at("status"), "ok");
  expect_figure(dir_ / "plan.png");
  EXPECT_EQ(files_in(dir_), std::vector<std::string>{"plan.png"});
}

// The figure read the GA's population from every result, and the default planner's result has none:
// `plan --plot` failed for every scenario that did not choose the GA.
TEST_F(PlotTest, PlotsAPlanOfTheDefaultPlanner) {
  const CliRun run = run_cli(fmt::format("plan {} -q --algorithm fast --out {} --plot {}",
                                         source("examples/paper-scenario-1.yaml"), quoted(dir_ / "plan.json"),
                                         quoted(dir_ / "plan.png")));
  EXPECT_EQ(run.exit_code, 0) << run.err;
  expect_figure(dir_ / "plan.png");
}

// Issue #16: every risk and its keep-out circle, the chain's control polygons (the legend of the
// plan view, as plot_result.py --report gives it).
TEST_F(PlotTest, PlotsAPlanPastSeveralRisks) {
  for (const char* example : {"examples/two-risks.yaml", "examples/minefield.yaml"}) {
    const fs::path json_file = dir_ / "plan.json";
    ASSERT_EQ(run_cli(fmt::format("plan {} -q --out {}", source(example), quoted(json_file))).exit_code, 0) << example;
    const std::string command = fmt::format("/usr/bin/python3 {} {} -o {} --report {} 2>{}", source("tools/plot_result.py"),
                                            quoted(json_file), quoted(dir_ / "plan.png"), quoted(dir_ / "layout.json"),
                                            quoted(dir_ / "err"));
    ASSERT_EQ(std::system(command.c_str()), 0) << read_text(dir_ / "err");
    expect_figure(dir_ / "plan.png");
    std::vector<std::string> labels;
    const json layout = json::parse(read_text(dir_ / "layout.json"));
    for (const json& ax : layout.at("axes"))
      if (!ax.at("legend").is_null())
        for (const json& e : ax["legend"].at("entries")) labels.push_back(e.at("label"));
    for (const char* label : {"risk points", "keep-out circles", "avoidance path", "control polygons, one per segment"})
      EXPECT_NE(std::find(labels.begin(), labels.end(), label), labels.end()) << example << ": " << label;
  }
}

// The figure read each waypoint's heading_deg, which waypoints in the scenario frame do not have:
// `--frame scenario --plot` failed for every scenario. The figure is drawn from the path frame.
TEST_F(PlotTest, PlotsAPlanWhoseWaypointsAreInTheScenarioFrame) {
  for (const char* example : {"examples/paper-scenario-1.yaml", "examples/two-risks.yaml"}) {
    const CliRun run = run_cli(fmt::format("plan {} -q --frame scenario --out {} --plot {}", source(example),
                                           quoted(dir_ / "plan.json"), quoted(dir_ / "plan.png")));
    EXPECT_EQ(run.exit_code, 0) << example << ": " << run.err;
    EXPECT_EQ(json::parse(read_text(dir_ / "plan.json")).at("waypoints_frame"), "scenario");
    expect_figure(dir_ / "plan.png");
  }
}

TEST_F(PlotTest, InfeasiblePlanStillPlotsAndExitsTwo) {
  const CliRun run = run_cli(fmt::format("plan {} -q --out {} --plot {}", source("tests/data/cli-narrow-corridor.yaml"),
                                      quoted(dir_ / "plan.json"), quoted(dir_ / "plan.png")));
  EXPECT_EQ(run.exit_code, 2) << run.err;
  EXPECT_EQ(json::parse(read_text(dir_ / "plan.json")).at("status"), "infeasible");
  expect_figure(dir_ / "plan.png");
}

// Issue #13: a failing run changes nothing, so a figure that cannot be drawn takes the JSON with it
// (the format is checked before any work).
TEST_F(PlotTest, PlotFailureInPlanIsAnErrorAndWritesNothing) {
  const CliRun run = run_cli(fmt::format("evaluate {} --params {} --out {} --plot {}",
                                      source("examples/paper-scenario-1.yaml"), published_1,
                                      quoted(dir_ / "result.json"), quoted(dir_ / "figure.gif")));
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find("riskpath: error: "), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("unsupported figure format"), std::string::npos) << run.err;
  EXPECT_TRUE(files_in(dir_).empty());
}

TEST_F(PlotTest, PlotsTheComparisonSample) {
  const CliRun run = run_cli(fmt::format("plot {} -q -o {}", source("tests/data/plot-compare-sample.json"),
                                      quoted(dir_ / "compare.png")));
  EXPECT_EQ(run.exit_code, 0) << run.err;
  expect_figure(dir_ / "compare.png");
}

/// A box [x0, y0, x1, y1] (pixels) of a --report layout.
struct Box {
  double x0, y0, x1, y1;
  explicit Box(const json& b) : x0(b.at(0)), y0(b.at(1)), x1(b.at(2)), y1(b.at(3)) {}
  /// They share more than half a pixel each way (touching is not overlapping).
  bool overlaps(const Box& o) const {
    return std::min(x1, o.x1) - std::max(x0, o.x0) > 0.5 && std::min(y1, o.y1) - std::max(y0, o.y0) > 0.5;
  }
  bool inside(const Box& o) const { return x0 >= o.x0 - 0.5 && y0 >= o.y0 - 0.5 && x1 <= o.x1 + 0.5 && y1 <= o.y1 + 0.5; }
};
std::ostream& operator<<(std::ostream& out, const Box& b) {
  return out << fmt::format("[{}, {}, {}, {}]", b.x0, b.y0, b.x1, b.y1);
}

// Issue #13: with every algorithm the comparison figure was unreadable (a 300-character best-known
// text as a legend entry, the legend over the plan view, 13 optimisers on a 10-colour cycle, the box
// plot's names overlapping); the 3-optimiser sample did not show it. The fixture is real output:
// `riskpath compare examples/paper-scenario-1.yaml --runs 5 --evaluations 2000 --out FILE`.
// plot_result.py --report gives the layout as drawn, checked here.
TEST_F(PlotTest, ComparisonOfEveryAlgorithmIsReadable) {
  const std::string fixture = "tests/data/plot-compare-all-algorithms.json";
  const json comparison = json::parse(read_text(fs::path(RISKPATH_SOURCE_DIR) / fixture));
  std::vector<std::string> names;
  for (const json& a : comparison.at("algorithms")) names.push_back(a.at("name"));
  ASSERT_EQ(names.size(), 13u);
  const std::string command = fmt::format("/usr/bin/python3 {} {} -o {} --report {} 2>{}", source("tools/plot_result.py"),
                                          source(fixture), quoted(dir_ / "compare.png"), quoted(dir_ / "layout.json"),
                                          quoted(dir_ / "err"));
  ASSERT_EQ(std::system(command.c_str()), 0) << read_text(dir_ / "err");
  expect_figure(dir_ / "compare.png");
  const json layout = json::parse(read_text(dir_ / "layout.json"));
  ASSERT_EQ(layout.at("size_px"), json::array({1200, 900}));
  const Box figure(json::array({0, 0, 1200, 900}));

  std::vector<json> entries;  // every legend entry of the figure
  std::vector<Box> framed;    // the boxes of the axes drawn with a frame: plots, colour bar
  for (const json& ax : layout.at("axes")) {
    if (ax.at("frame")) framed.emplace_back(ax.at("box"));
  }
  for (const json& ax : layout.at("axes")) {
    const Box panel(ax.at("box"));
    const json& ticks = ax.at("tick_labels");
    for (std::size_t i = 0; i < ticks.size(); ++i) {
      const Box tick(ticks[i].at("box"));
      EXPECT_TRUE(tick.inside(figure)) << ticks[i];
      for (std::size_t j = i + 1; j < ticks.size(); ++j) {
        EXPECT_FALSE(tick.overlaps(Box(ticks[j].at("box")))) << ticks[i] << " and " << ticks[j];
      }
    }
    if (ax.at("legend").is_null()) continue;
    const Box legend(ax.at("legend").at("box"));
    EXPECT_TRUE(legend.inside(figure)) << legend;
    EXPECT_FALSE(ax.at("frame")) << "a legend inside a plot: " << ax.at("title");
    EXPECT_TRUE(legend.inside(panel)) << "the legend " << legend << " runs out of its panel " << panel;
    for (const Box& plot : framed) EXPECT_FALSE(legend.overlaps(plot)) << legend << " covers " << plot;
    for (const json& entry : ax.at("legend").at("entries")) entries.push_back(entry);
  }

  std::set<std::string> colours;
  for (const std::string& name : names) {
    std::vector<json> own;
    std::copy_if(entries.begin(), entries.end(), std::back_inserter(own), [&](const json& e) {
      return e.at("label").get<std::string>().rfind(name + " ", 0) == 0;
    });
    ASSERT_EQ(own.size(), 1u) << name;
    colours.insert(own[0].at("color").get<std::string>());
  }
  EXPECT_EQ(colours.size(), names.size()) << "two optimisers share a colour";
  for (const json& entry : entries) EXPECT_LE(entry.at("label").get<std::string>().size(), 40u) << entry;
  EXPECT_TRUE(std::any_of(entries.begin(), entries.end(), [](const json& e) {
    return e.at("label").get<std::string>().rfind("best known 19.6598", 0) == 0;
  }));

  // the box plot names every optimiser on its axis
  std::vector<std::string> ticks;
  for (const json& ax : layout.at("axes")) {
    for (const json& tick : ax.at("tick_labels")) ticks.push_back(tick.at("text"));
  }
  for (const std::string& name : names) {
    EXPECT_TRUE(std::any_of(ticks.begin(), ticks.end(), [&](const std::string& t) {
      return t.rfind(name + " (", 0) == 0 || t.rfind(name + "* (", 0) == 0;
    })) << name;
  }
}

TEST_F(PlotTest, MissingKeyIsOneLineErrorAndWritesNothing) {
  json result = json::parse(read_text(evaluated("examples/paper-scenario-1.yaml", published_1, "full.json")));
  result.erase("limits");
  std::ofstream(dir_ / "broken.json") << result.dump();
  const CliRun run = run_cli(fmt::format("plot {} -o {}", quoted(dir_ / "broken.json"), quoted(dir_ / "broken.png")));
  expect_one_line_error(run, "broken.json: missing key 'limits'");
  EXPECT_EQ(files_in(dir_), (std::vector<std::string>{"broken.json", "full.json"}));
}

TEST_F(PlotTest, NotAResultIsOneLineError) {
  std::ofstream(dir_ / "other.json") << R"({"type": "FeatureCollection"})";
  expect_one_line_error(run_cli("plot " + quoted(dir_ / "other.json")), "not a riskpath result");
  std::ofstream(dir_ / "garbage.json") << "{not json";
  expect_one_line_error(run_cli("plot " + quoted(dir_ / "garbage.json")), "garbage.json: not valid JSON");
}

TEST_F(PlotTest, MissingFileIsOneLineError) {
  expect_one_line_error(run_cli("plot " + quoted(dir_ / "absent.json")), "absent.json: no such file");
  EXPECT_TRUE(files_in(dir_).empty());
}

TEST_F(PlotTest, UnsupportedFormatIsOneLineError) {
  const fs::path result = evaluated("examples/paper-scenario-1.yaml", published_1, "scenario-1.json");
  expect_one_line_error(run_cli(fmt::format("plot {} -o {}", quoted(result), quoted(dir_ / "figure.jpg"))),
                        "unsupported figure format '.jpg'");
}

TEST_F(PlotTest, UnwritableOutputIsOneLineError) {
  const fs::path result = evaluated("examples/paper-scenario-1.yaml", published_1, "scenario-1.json");
  expect_one_line_error(run_cli(fmt::format("plot {} -o {}", quoted(result), quoted(dir_ / "no-dir" / "f.png"))),
                        "cannot write");
}

TEST_F(PlotTest, MissingMatplotlibSaysWhatToInstall) {
  const fs::path fake = dir_ / "fake-site" / "matplotlib";
  fs::create_directories(fake);
  std::ofstream(fake / "__init__.py") << "raise ImportError('no matplotlib here', name='matplotlib')\n";
  const fs::path result = evaluated("examples/paper-scenario-1.yaml", published_1, "scenario-1.json");
  const CliRun run = run_cli("plot " + quoted(result), "env PYTHONPATH=" + quoted(dir_ / "fake-site"));
  expect_one_line_error(run, "apt-get install python3-matplotlib python3-numpy");
  EXPECT_FALSE(fs::exists(dir_ / "scenario-1.png"));
}

TEST_F(PlotTest, MissingPythonSaysWhatToInstall) {
  const fs::path result = evaluated("examples/paper-scenario-1.yaml", published_1, "scenario-1.json");
  const CliRun run = run_cli("plot " + quoted(result), "env RISKPATH_PYTHON=" + quoted(dir_ / "no-python3"));
  expect_one_line_error(run, "apt-get install python3-matplotlib python3-numpy");
}

TEST_F(PlotTest, MissingScriptIsOneLineError) {
  const fs::path result = evaluated("examples/paper-scenario-1.yaml", published_1, "scenario-1.json");
  const CliRun run = run_cli("plot " + quoted(result), "env RISKPATH_PLOT_SCRIPT=" + quoted(dir_ / "absent.py"));
  expect_one_line_error(run, "RISKPATH_PLOT_SCRIPT");
}

// Issue #13: a damaged trace named a Python KeyError, a non-JSON file Python's "Expecting value".
TEST_F(PlotTest, DamagedTraceOrNonJsonNamesWhatIsWrong) {
  const fs::path trace = dir_ / "trace.json";
  ASSERT_EQ(run_cli(fmt::format("simulate {} -q --out {}", source("examples/paper-scenario-1.yaml"), quoted(trace))).exit_code, 0);
  json data = json::parse(read_text(trace));
  data["trace"][3].erase("t_s");
  std::ofstream(dir_ / "damaged.json") << data.dump();
  expect_one_line_error(run_cli("plot " + quoted(dir_ / "damaged.json")), "damaged.json: not a complete riskpath result, comparison or trace (missing key 't_s')");
  std::ofstream(dir_ / "scenario.json") << "frame: local\n";
  expect_one_line_error(run_cli("plot " + quoted(dir_ / "scenario.json")),
                        "scenario.json: not valid JSON (Expecting value at line 1, column 1); riskpath plot reads");
  EXPECT_EQ(files_in(dir_), (std::vector<std::string>{"damaged.json", "scenario.json", "trace.json"}));
}

}  // namespace
