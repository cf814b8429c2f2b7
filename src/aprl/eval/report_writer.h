// Writes `aprl report`'s files: curves.csv (the learning curves' mean and standard error), the figures
// (PNG and SVG, drawn by tools/plot_runs.py with matplotlib), report.md, and report.html with the figures
// embedded.
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "aprl/eval/report_data.h"

namespace aprl {

inline constexpr char kCurvesFile[] = "curves.csv";

struct PlotSettings {
  std::string python;            // interpreter with matplotlib; empty: $APRL_PYTHON, else /usr/bin/python3
  std::filesystem::path script;  // empty: tools/plot_runs.py of the source tree
};

// The paper's two figures: "comparisons" (APRL, the prior system, no regularisation, the safety critic, and
// any method it does not know) and "ablations" (APRL and its variants), each with the methods present.
std::vector<std::pair<std::string, std::vector<std::string>>> FigureGroups(
    const std::vector<std::string>& methods);

// Writes every file into `out` (created if needed). Throws std::runtime_error with the plotter's output when
// drawing fails; the tables are written first.
void WriteReport(const ReportData& data, const ReportSettings& settings, const std::filesystem::path& out,
                 const PlotSettings& plot);

}  // namespace aprl
