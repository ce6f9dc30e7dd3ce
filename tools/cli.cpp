#include "cli.hpp"

#include <exception>
#include <iostream>

#include "riskpath/result_io.hpp"

namespace riskpath::cli {

void log(bool quiet, const std::string& line) {
  if (!quiet) std::cerr << line << '\n';
}

void write_outputs(const std::vector<std::pair<std::string, std::string>>& files, const std::string& stdout_text) {
  for (const auto& [file, content] : files) write_file_atomic(file, content);
  if (!stdout_text.empty()) std::cout << stdout_text << std::flush;
}

int run_commands(CLI::App& app, const std::vector<Command>& commands, int argc, char** argv) {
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
    std::string message = e.what();
    for (char& c : message)
      if (c == '\n' || c == '\r') c = ' ';  // one line, whatever the message holds
    std::cerr << "riskpath: error: " << message << '\n';
    return exit_error;
  }
}

}  // namespace riskpath::cli
