#include "cli.hpp"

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

}  // namespace riskpath::cli
