#include "aprl/eval/report_writer.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>

#include "aprl/core/atomic_file.h"
#include "aprl/core/child_process.h"
#include "aprl/core/error.h"
#include "aprl/eval/report_document.h"
#include "aprl/train/config.h"

namespace aprl {
namespace {

const std::set<std::string> kAblations = {"hard_constraint", "non_adaptive", "reward_reg"};

std::string Fixed(double value, int digits) {
  char text[48];
  std::snprintf(text, sizeof(text), "%.*f", digits, value);
  return text;
}

// "mean ± se", or "-" when there is no value.
std::string PlusMinus(const MeanSe& m, int digits) {
  if (m.n == 0) return "-";
  return Fixed(m.mean, digits) + " ± " + Fixed(m.se, digits);
}

// A share as "mean ± se" in percent, or "-".
std::string Percent(const MeanSe& m) {
  return PlusMinus({.mean = 100 * m.mean, .se = 100 * m.se, .n = m.n}, 0);
}

void WriteCurves(const ReportData& data, const std::filesystem::path& path) {
  std::ostringstream csv;
  csv.precision(10);
  csv << "method,metric,step,mean,se,n\n";
  for (const Curve& c : data.curves) {
    for (size_t i = 0; i < c.steps.size(); ++i) {
      csv << c.method << "," << c.metric << "," << c.steps[i] << "," << c.values[i].mean << ","
          << c.values[i].se << "," << c.values[i].n << "\n";
    }
  }
  WriteFileAtomically(path, csv.str());
}

std::string PythonWithMatplotlib(const PlotSettings& plot) {
  if (!plot.python.empty()) return plot.python;
  if (const char* env = std::getenv("APRL_PYTHON"); env != nullptr && *env != '\0') return env;
  // Debian's interpreter, where python3-matplotlib is installed, even when another python3 comes first in
  // PATH
  return std::filesystem::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
}

void DrawFigures(const std::vector<std::pair<std::string, std::vector<std::string>>>& groups,
                 const std::filesystem::path& out, const PlotSettings& plot) {
  const std::filesystem::path script =
      plot.script.empty() ? ResolveDataPath("tools/plot_runs.py") : plot.script;
  std::vector<std::string> command = {PythonWithMatplotlib(plot),   script.string(), "--curves",
                                      (out / kCurvesFile).string(), "--out",         out.string()};
  for (const auto& [name, methods] : groups) {
    std::string list;
    for (const auto& m : methods) list += (list.empty() ? "" : ",") + m;
    command.push_back("--figure");
    command.push_back(name + "=" + list);
  }
  const std::filesystem::path log = out / "plot.log";
  std::filesystem::remove(log);
  ChildProcess plotter(command, log);
  if (plotter.Wait() != 0) {
    std::ifstream in(log);
    std::stringstream text;
    text << in.rdbuf();
    throw std::runtime_error("drawing the figures failed (" + command[0] + " " + script.string() + "):\n" +
                             text.str() + "python3-matplotlib is installed by scripts/install_deps.sh");
  }
  std::filesystem::remove(log);
}

std::vector<std::string> Methods(const ReportData& data) {
  std::vector<std::string> methods;
  for (const auto& row : data.methods) methods.push_back(row.method);
  return methods;
}

void MethodTable(const ReportData& data, const ReportSettings& settings, ReportDocument& doc) {
  const std::string target = Fixed(settings.velocity_target, 2);
  doc.Heading("Methods");
  doc.Paragraph(
      "Mean ± standard error across seeds. Final velocity: mean training forward velocity over the last " +
      Fixed(100 * settings.final_fraction, 0) +
      " % of the steps. Evaluation: the deterministic policy the run delivers (summary.json): its last "
      "step's, or with eval.select_policy the fastest on validation episodes of it and the kept checkpoints' "
      "(earlier policies: the runs where that is an earlier step's); along +x: its world-x progress as a "
      "share of its body-frame distance, put-backs: lateral drifts per episode that put it back on the path. "
      "Steps to " +
      target +
      " m/s: first logged step whose forward velocity reaches it, over the "
      "runs that reached it (count in brackets).");
  std::vector<std::vector<std::string>> rows;
  for (const MethodRow& m : data.methods) {
    rows.push_back({m.method, std::to_string(m.runs), std::to_string(m.steps), PlusMinus(m.final_velocity, 3),
                    PlusMinus(m.eval_velocity, 3), std::to_string(m.earlier_policies),
                    Percent(m.eval_straight), PlusMinus(m.eval_drifts, 1), PlusMinus(m.falls, 1),
                    PlusMinus(m.steps_to_target, 0) + " (" + std::to_string(m.reached) + "/" +
                        std::to_string(m.runs) + ")",
                    PlusMinus(m.wall_minutes, 1)});
  }
  doc.Table({"method", "seeds", "steps", "final velocity (m/s)", "eval velocity (m/s)", "earlier policies",
             "along +x (%)", "put-backs", "falls", "steps to " + target + " m/s", "wall time (min)"},
            rows);
}

void RunTable(const ReportData& data, ReportDocument& doc) {
  doc.Heading("Runs");
  std::vector<std::vector<std::string>> rows;
  for (const RunStats& r : data.runs) {
    rows.push_back({r.run.method, std::to_string(r.run.seed), std::to_string(r.steps),
                    Fixed(r.final_velocity, 3), r.eval_velocity ? Fixed(*r.eval_velocity, 3) : "-",
                    std::to_string(r.policy_step), std::to_string(r.falls),
                    r.steps_to_target ? std::to_string(*r.steps_to_target) : "never",
                    Fixed(r.wall_seconds / 60, 1), r.run.dir.string()});
  }
  doc.Table({"method", "seed", "steps", "final velocity (m/s)", "eval velocity (m/s)", "policy of step",
             "falls", "steps to target", "wall time (min)", "folder"},
            rows);
}

std::string Sample(const SurpriseSample& s) {
  if (s.steps == 0) return "-";
  return Fixed(s.p50, 2) + " / " + Fixed(s.p99, 2) + " / " + Fixed(100 * s.above_threshold, 1) + " %";
}

// The surprise rule at work, from each run's limits.csv.
void SurpriseTable(const ReportData& data, ReportDocument& doc) {
  if (data.limits.empty()) return;
  doc.Heading("The soft limit's surprise");
  doc.Paragraph(
      "From each run's limits.csv, over the steps where the surprise counts: the surprise's median / 99th "
      "percentile / share at or above Δ_M on calm steps, on the " +
      std::to_string(data.limits.front().settings.before_fall_steps) +
      " steps before a fall, and on the falls' own transitions; the shrinks that came on a fall's "
      "transition or just before one, and those that came within " +
      std::to_string(data.limits.front().settings.burst_steps) + " steps of the previous shrink (a burst).");
  std::vector<std::vector<std::string>> rows;
  for (const RunLimits& r : data.limits) {
    const LimitsStats& s = r.stats;
    rows.push_back({r.run.method, std::to_string(r.run.seed), Fixed(r.settings.threshold, 2),
                    std::to_string(s.shrinks), std::to_string(s.shrinks_at_falls),
                    std::to_string(s.shrinks_before_falls), std::to_string(s.shrinks_in_bursts),
                    std::to_string(s.falls), Sample(s.calm), Sample(s.before_fall), Sample(s.at_fall)});
  }
  doc.Table({"method", "seed", "Δ_M", "shrinks", "shrinks at a fall", "shrinks just before", "in a burst",
             "falls", "surprise: calm", "before a fall", "at a fall"},
            rows);
}

// Falls per 1 000 steps against A, for the runs whose method has A.
void FallRateTable(const ReportData& data, ReportDocument& doc) {
  std::vector<std::vector<std::string>> bins;
  const std::vector<LimitBin>* edges = nullptr;
  for (const RunLimits& r : data.limits) {
    if (r.stats.limit_bins.empty()) continue;
    edges = &r.stats.limit_bins;
    std::vector<std::string> row = {r.run.method, std::to_string(r.run.seed)};
    for (const LimitBin& b : r.stats.limit_bins)
      row.push_back(b.steps == 0 ? "-" : Fixed(b.FallsPerThousand(), 1) + " (" + std::to_string(b.steps) + ")");
    bins.push_back(row);
  }
  if (edges == nullptr) return;
  doc.Paragraph("Falls per 1 000 steps at each level of A (steps taken there in brackets).");
  std::vector<std::string> header = {"method", "seed"};
  for (const LimitBin& b : *edges)
    header.push_back("A " + Fixed(b.lower, 1) + "–" + Fixed(b.upper, 1));
  doc.Table(header, bins);
}

void ScenarioTable(const ReportData& data, ReportDocument& doc) {
  if (data.scenarios.empty()) return;
  const std::vector<std::string> methods = Methods(data);
  std::vector<ScenarioCell> cells = data.scenarios;
  std::stable_sort(cells.begin(), cells.end(), [&methods](const ScenarioCell& a, const ScenarioCell& b) {
    auto rank = [&methods](const std::string& m) {
      return std::find(methods.begin(), methods.end(), m) - methods.begin();
    };
    return rank(a.method) < rank(b.method);
  });
  doc.Heading("Scenarios");
  doc.Paragraph(
      "Evaluation protocol of each scenario (eval/<scenario>.json): forward velocity and time to "
      "cover the path, mean ± standard error across seeds, before and after `aprl finetune`.");
  std::vector<std::vector<std::string>> rows;
  for (const ScenarioCell& c : cells) {
    rows.push_back({c.method, c.scenario, PlusMinus(c.before_velocity, 3), PlusMinus(c.after_velocity, 3),
                    PlusMinus(c.before_finish, 2), PlusMinus(c.after_finish, 2),
                    std::to_string(std::max(c.before_velocity.n, c.after_velocity.n))});
  }
  doc.Table({"method", "scenario", "velocity before (m/s)", "velocity after (m/s)", "finish before (s)",
             "finish after (s)", "seeds"},
            rows);
}

void ConfigTable(const ReportData& data, ReportDocument& doc) {
  const std::vector<std::string> methods = Methods(data);
  doc.Heading("Configs");
  std::string files;
  for (const auto& m : methods)
    files += (files.empty() ? "" : ", ") + m + ": " + data.method_config.at(m).string();
  doc.Paragraph("Full configs: " + files +
                ". The keys in which the methods differ (the seed and thread "
                "count aside):");
  std::vector<std::vector<std::string>> rows;
  for (const auto& [key, by_method] : data.config_differences) {
    std::vector<std::string> row = {key};
    for (const auto& m : methods) row.push_back(by_method.at(m));
    rows.push_back(row);
  }
  std::vector<std::string> header = {"key"};
  header.insert(header.end(), methods.begin(), methods.end());
  doc.Table(header, rows);
}

}  // namespace

std::vector<std::pair<std::string, std::vector<std::string>>> FigureGroups(
    const std::vector<std::string>& methods) {
  std::vector<std::string> comparisons, ablations;
  for (const auto& m : methods) {
    if (m == "aprl") {
      comparisons.push_back(m);
      ablations.push_back(m);
    } else {
      (kAblations.count(m) ? ablations : comparisons).push_back(m);
    }
  }
  std::vector<std::pair<std::string, std::vector<std::string>>> groups = {{"comparisons", comparisons}};
  const bool any_ablation =
      std::any_of(methods.begin(), methods.end(), [](const auto& m) { return kAblations.count(m); });
  if (any_ablation) groups.push_back({"ablations", ablations});
  return groups;
}

void WriteReport(const ReportData& data, const ReportSettings& settings, const std::filesystem::path& out,
                 const PlotSettings& plot) {
  std::error_code error;
  std::filesystem::create_directories(out, error);
  if (error) throw InputError("cannot create report folder " + out.string() + ": " + error.message());
  WriteCurves(data, out / kCurvesFile);

  ReportDocument doc;
  doc.Heading("aprl report", 1);
  doc.Paragraph(
      std::to_string(data.runs.size()) + " training runs of " + std::to_string(data.methods.size()) +
      " methods. Curves: mean over seeds up to the shortest run's last step, shaded ± standard error "
      "(curves.csv holds the numbers). Episode return is logged only where an episode ended, and "
      "episodes end only at a fall, so its points are sparse and grow with the episode's length.");
  MethodTable(data, settings, doc);
  const auto groups = FigureGroups(Methods(data));
  for (const auto& [name, methods] : groups) {
    doc.Figure(name,
               std::string(name == "comparisons" ? "Comparisons" : "Ablations") +
                   ": cumulative falls, forward velocity (m/s) and episode return against environment steps");
  }
  ScenarioTable(data, doc);
  RunTable(data, doc);
  SurpriseTable(data, doc);
  FallRateTable(data, doc);
  ConfigTable(data, doc);
  WriteFileAtomically(out / "report.md", doc.ToMarkdown());
  DrawFigures(groups, out, plot);
  WriteFileAtomically(out / "report.html", doc.ToHtml(out));
}

}  // namespace aprl
