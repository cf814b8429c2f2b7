#include "aprl/eval/limits_stats.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "aprl/core/percentile.h"
#include "aprl/train/metrics_table.h"

namespace aprl {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

SurpriseSample Summarise(const std::vector<double>& surprise, double threshold) {
  SurpriseSample s;
  s.steps = static_cast<int64_t>(surprise.size());
  if (surprise.empty()) {
    s.p50 = s.p90 = s.p99 = s.above_threshold = kNaN;
    return s;
  }
  s.p50 = Percentile(surprise, 0.5);
  s.p90 = Percentile(surprise, 0.9);
  s.p99 = Percentile(surprise, 0.99);
  const auto above = std::count_if(surprise.begin(), surprise.end(), [&](double e) { return e >= threshold; });
  s.above_threshold = static_cast<double>(above) / static_cast<double>(surprise.size());
  return s;
}

// For each row, whether one of the next `window` rows is a fall (the row itself not counted).
std::vector<bool> JustBeforeAFall(const std::vector<double>& fell, int64_t window) {
  std::vector<bool> before(fell.size(), false);
  int64_t next_fall = -1;  // rows to the next fall after this one; -1: none
  for (size_t k = fell.size(); k-- > 0;) {
    if (next_fall >= 0) ++next_fall;
    before[k] = next_fall >= 1 && next_fall <= window;
    if (fell[k] == 1) next_fall = 0;
  }
  return before;
}

}  // namespace

double LimitBin::FallsPerThousand() const {
  return steps == 0 ? kNaN : 1000.0 * static_cast<double>(falls) / static_cast<double>(steps);
}

LimitsStats ReadLimitsStats(const std::filesystem::path& limits_csv, const LimitsStatsSettings& settings) {
  const MetricsTable table = MetricsTable::Read(limits_csv);
  const std::vector<double> step = table.Column("step"), surprise = table.Column("surprise"),
                            fell = table.Column("fell"), limit = table.Column("soft_limit"),
                            shrunk = table.Column("shrunk");
  const std::vector<bool> before = JustBeforeAFall(fell, settings.before_fall_steps);
  LimitsStats stats;
  std::vector<double> calm, before_fall, at_fall;
  double last_shrink = -std::numeric_limits<double>::infinity();
  if (std::any_of(limit.begin(), limit.end(), [](double a) { return std::isfinite(a); })) {
    for (size_t i = 0; i + 1 < settings.limit_edges.size(); ++i)
      stats.limit_bins.push_back({.lower = settings.limit_edges[i], .upper = settings.limit_edges[i + 1]});
  }
  for (size_t k = 0; k < step.size(); ++k) {
    ++stats.steps;
    const bool is_fall = fell[k] == 1;
    stats.falls += is_fall;
    if (shrunk[k] == 1) {
      ++stats.shrinks;
      stats.shrinks_at_falls += is_fall;
      stats.shrinks_before_falls += before[k];
      stats.shrinks_in_bursts += step[k] - last_shrink <= static_cast<double>(settings.burst_steps);
      last_shrink = step[k];
    }
    for (LimitBin& bin : stats.limit_bins) {
      if (limit[k] >= bin.lower && limit[k] < bin.upper) {
        ++bin.steps;
        bin.falls += is_fall;
      }
    }
    if (step[k] <= static_cast<double>(settings.from_step) || !std::isfinite(surprise[k])) continue;
    (is_fall ? at_fall : before[k] ? before_fall : calm).push_back(surprise[k]);
  }
  stats.calm = Summarise(calm, settings.threshold);
  stats.before_fall = Summarise(before_fall, settings.threshold);
  stats.at_fall = Summarise(at_fall, settings.threshold);
  return stats;
}

}  // namespace aprl
