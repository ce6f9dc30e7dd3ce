// riskpath: plans risk-avoidance paths (`plan`), reports on one given curve (`evaluate`), and the
// further subcommands registered below. Exit codes: see cli.hpp.

#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "cli.hpp"

namespace {

/// One line, whatever the message holds.
std::string one_line(std::string text) {
  for (char& c : text) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  return text;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace riskpath::cli;
  CLI::App app{"riskpath: risk-avoidance paths for ground vehicles (Xie et al., Drones 2025)"};
  app.set_version_flag("--version", std::string("riskpath ") + RISKPATH_VERSION);
  app.require_subcommand(1);
  const std::vector<Command> commands = {add_plan(app), add_evaluate(app), add_plot(app), add_simulate(app),
                                         add_compare(app)};

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  try {
    for (const Command& command : commands)
      if (command.app->parsed()) return command.run();
    return exit_error;
  } catch (const std::exception& e) {
    std::cerr << "riskpath: error: " << one_line(e.what()) << '\n';
    return exit_error;
  }
}
