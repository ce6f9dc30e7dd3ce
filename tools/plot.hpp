#pragma once
// Figures: runs tools/plot_result.py under /usr/bin/python3 (matplotlib) on a result or comparison JSON.

#include <filesystem>
#include <string>

namespace riskpath::cli {

/// Draws the figure of `json_file` (a `plan`/`evaluate` result or a `compare` JSON; the script tells
/// them apart by their keys) into `out_file` (.png, .svg or .pdf), written whole or not at all.
/// `title` names the figure (default: the scenario or file name). Logs the file written unless
/// quiet. Throws riskpath::Error with the script's one-line message on failure, or saying what to
/// install when /usr/bin/python3 or matplotlib is missing.
/// The interpreter is $RISKPATH_PYTHON (default /usr/bin/python3), the script $RISKPATH_PLOT_SCRIPT
/// (default the source tree's tools/plot_result.py).
void render_plot(const std::filesystem::path& json_file, const std::filesystem::path& out_file, bool quiet,
                 const std::string& title = {});

/// As render_plot, for JSON held in memory (e.g. a result that went to stdout): through a temporary file.
void render_plot_text(const std::string& json_text, const std::filesystem::path& out_file, bool quiet,
                      const std::string& title = {});

}  // namespace riskpath::cli
