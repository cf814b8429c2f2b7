// What a run's soft-limit trace (limits.csv) says about its surprise rule: the surprise's distribution on
// calm steps, on the steps just before a fall and on the falls themselves, how many shrinks came at or just
// before a fall or in a burst after another shrink, and the falls per 1 000 steps at each level of A (issue
// 16: why APRL shrinks as it does).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace aprl {

struct LimitsStatsSettings {
  int64_t from_step = 0;          // the surprise counts from this step on (start_training + surprise_start)
  double threshold = 1.5;         // Δ_M
  int64_t before_fall_steps = 5;  // "just before a fall": the steps 1 … this many before one
  int64_t burst_steps = 200;      // a shrink this many steps or fewer after the previous one is in a burst
  std::vector<double> limit_edges = {0.0, 0.2, 0.3, 0.4, 0.5, 0.6, 1.0};  // bins of A for the fall rates
};

// The surprise on one kind of step (from from_step on); the quantiles are NaN when there is none.
struct SurpriseSample {
  int64_t steps = 0;
  double p50 = 0, p90 = 0, p99 = 0;
  double above_threshold = 0;  // share of the steps with surprise ≥ Δ_M
};

// Steps taken with A in [lower, upper), and the falls among them.
struct LimitBin {
  double lower = 0, upper = 0;
  int64_t steps = 0, falls = 0;
  double FallsPerThousand() const;  // NaN without steps
};

struct LimitsStats {
  int64_t steps = 0, falls = 0, shrinks = 0;
  int64_t shrinks_at_falls = 0;      // on a fall's own transition
  int64_t shrinks_before_falls = 0;  // on one of the before_fall_steps steps before a fall
  int64_t shrinks_in_bursts = 0;     // within burst_steps of the previous shrink
  SurpriseSample calm;               // neither a fall nor just before one
  SurpriseSample before_fall;        // the steps just before a fall
  SurpriseSample at_fall;            // the falls' own transitions
  std::vector<LimitBin> limit_bins;  // empty for methods without A
};

// Reads `limits_csv`; InputError naming the file when it cannot be read or lacks a column.
LimitsStats ReadLimitsStats(const std::filesystem::path& limits_csv, const LimitsStatsSettings& settings);

}  // namespace aprl
