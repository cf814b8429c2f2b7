// `aprl report`: the paper's comparison figures and tables from finished (or running) run folders.
#include <iostream>
#include <memory>

#include "aprl/app/commands.h"
#include "aprl/app/config_options.h"
#include "aprl/core/error.h"
#include "aprl/eval/report_data.h"
#include "aprl/eval/report_writer.h"
#include "aprl/train/sweep.h"

namespace aprl {
namespace {

struct ReportOptions {
  std::vector<std::string> runs;
  std::string out;
  std::string methods;
  double velocity_target = 0.3;
};

}  // namespace

void AddReportCommand(CLI::App& app) {
  auto o = std::make_shared<ReportOptions>();
  CLI::App* command =
      app.add_subcommand("report", "Figures and tables of the paper's comparisons from run folders");
  command->add_option("--runs", o->runs, "folders holding run folders, e.g. sweeps/NAME or runs (repeatable)")
      ->required()
      ->take_all();
  command->add_option("--out", o->out, "report folder (default <first --runs>/report)");
  command->add_option("--methods", o->methods, "only these methods, in this order, e.g. aprl,restricted");
  command
      ->add_option("--velocity-target", o->velocity_target,
                   "m/s of the 'steps to reach' column (default 0.3)")
      ->check(Positive());
  command->callback([o] {
    ReportSettings settings;
    settings.velocity_target = o->velocity_target;
    if (!o->methods.empty()) settings.methods = ParseMethods(o->methods);
    std::vector<std::filesystem::path> roots(o->runs.begin(), o->runs.end());
    const ReportData data = BuildReport(FindRuns(roots), settings);
    for (const std::string& warning : data.warnings) std::cerr << "warning: " << warning << "\n";
    const std::filesystem::path out =
        o->out.empty() ? roots.front() / "report" : std::filesystem::path(o->out);
    WriteReport(data, settings, out, PlotSettings{});
    std::cout << "report of " << data.runs.size() << " runs (" << data.methods.size()
              << " methods): " << (out / "report.md").string() << ", " << (out / "report.html").string()
              << "\n";
  });
}

}  // namespace aprl
