#pragma once
// Shared pieces of the riskpath command line: exit codes, subcommand registration, logging and
// output writing. Each subcommand lives in its own cmd_*.cpp and registers itself in riskpath.cpp.

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>

namespace riskpath::cli {

constexpr int exit_ok = 0;          ///< planned, evaluated, done
constexpr int exit_error = 1;       ///< bad input or any other failure (one line on stderr)
constexpr int exit_infeasible = 2;  ///< no feasible path

/// A registered subcommand: its CLI11 app and what runs it once the command line is parsed.
struct Command {
  CLI::App* app = nullptr;
  std::function<int()> run;
};

Command add_plan(CLI::App& app);      ///< riskpath plan (cmd_plan.cpp)
Command add_evaluate(CLI::App& app);  ///< riskpath evaluate (cmd_plan.cpp)
Command add_plot(CLI::App& app);      ///< riskpath plot (cmd_plot.cpp)
Command add_simulate(CLI::App& app);  ///< riskpath simulate (cmd_simulate.cpp)
Command add_compare(CLI::App& app);   ///< riskpath compare (cmd_compare.cpp, in riskpath-compare)
Command add_bench(CLI::App& app);     ///< riskpath bench (cmd_bench.cpp, in riskpath-compare)

/// Parses the command line and runs the parsed command; errors become one line on stderr.
int run_commands(CLI::App& app, const std::vector<Command>& commands, int argc, char** argv);

/// Progress and summaries on stderr, unless quiet.
void log(bool quiet, const std::string& line);

/// Files of one run, all computed before any is written: each is written whole (atomically).
/// `stdout_text`, if not empty, goes to stdout after the files, so that a failed write leaves
/// stdout empty.
void write_outputs(const std::vector<std::pair<std::string, std::string>>& files, const std::string& stdout_text);

}  // namespace riskpath::cli
