#include "aprl/train/interval_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "aprl/core/error.h"

namespace aprl {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kStateVersion = 1;

double Quantile(std::vector<double> values, double q) {
  if (values.empty()) return kNaN;
  const size_t k = static_cast<size_t>(q * static_cast<double>(values.size() - 1) + 0.5);
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(k), values.end());
  return values[k];
}

}  // namespace

double IntervalMetrics::Mean::value() const { return count > 0 ? sum / static_cast<double>(count) : kNaN; }

std::vector<std::string> IntervalMetrics::Columns() {
  std::vector<std::string> c = {"step",
                                "episodes",
                                "falls",
                                "updates",
                                "shrinks",
                                "resets",
                                "sim_warnings",
                                "shrinks_in_interval",
                                "episode_return",
                                "episode_length",
                                "forward_velocity",
                                "soft_limit",
                                "fraction_outside",
                                "dynamics_error",
                                "dynamics_error_median",
                                "dynamics_error_p95",
                                "dynamics_error_p99",
                                "critic_loss",
                                "actor_loss",
                                "penalty",
                                "temperature",
                                "entropy",
                                "q_mean",
                                "dynamics_loss",
                                "safety_loss"};
  for (std::string_view name : kRewardTermNames) c.push_back("reward_" + std::string(name));
  for (const char* timing : {"env_steps_per_s", "updates_per_s", "wall_s"}) c.push_back(timing);
  return c;
}

void IntervalMetrics::AddStep(double forward_velocity, const RewardTerms& terms, double soft_limit,
                              const Eigen::VectorXf& action) {
  velocity_.Add(forward_velocity);
  // A method without a soft limit passes NaN: both columns then stay empty.
  if (!std::isnan(soft_limit)) {
    soft_limit_.Add(soft_limit);
    outside_.Add(static_cast<double>((action.array().abs() > static_cast<float>(soft_limit)).count()) /
                 static_cast<double>(action.size()));
  }
  for (int i = 0; i < kNumRewardTerms; ++i) terms_[i].Add(terms.values[i]);
}

void IntervalMetrics::AddDynamicsError(double error) { dynamics_errors_.push_back(error); }

void IntervalMetrics::AddUpdate(const UpdateInfo& info) {
  critic_loss_.Add(info.critic_loss);
  temperature_.Add(info.temperature);
  // Means over the actor steps (CrossQ's come every policy_delay updates).
  if (info.actor_steps > 0) {
    actor_loss_.Add(info.actor_loss);
    penalty_.Add(info.penalty);
    entropy_.Add(info.entropy);
  }
  q_mean_.Add(info.q_mean);
  dynamics_loss_.Add(info.dynamics_loss);
}

void IntervalMetrics::AddEpisode(double episode_return, int length) {
  episode_return_.Add(episode_return);
  episode_length_.Add(length);
}

double IntervalMetrics::forward_velocity() const { return velocity_.value(); }
double IntervalMetrics::episode_return() const { return episode_return_.value(); }

std::vector<double> IntervalMetrics::TakeRow(const RunCounters& counters, double interval_wall_seconds) {
  double error_mean = kNaN;
  if (!dynamics_errors_.empty()) {
    error_mean = 0;
    for (double e : dynamics_errors_) error_mean += e;
    error_mean /= static_cast<double>(dynamics_errors_.size());
  }
  const double seconds = std::max(interval_wall_seconds, 1e-9);
  std::vector<double> row = {static_cast<double>(counters.step),
                             static_cast<double>(counters.episodes),
                             static_cast<double>(counters.falls),
                             static_cast<double>(counters.updates),
                             static_cast<double>(counters.shrinks),
                             static_cast<double>(counters.resets),
                             static_cast<double>(counters.sim_warnings),
                             static_cast<double>(counters.shrinks - shrinks_at_start_),
                             episode_return_.value(),
                             episode_length_.value(),
                             velocity_.value(),
                             soft_limit_.value(),
                             outside_.value(),
                             error_mean,
                             Quantile(dynamics_errors_, 0.5),
                             Quantile(dynamics_errors_, 0.95),
                             Quantile(dynamics_errors_, 0.99),
                             critic_loss_.value(),
                             actor_loss_.value(),
                             penalty_.value(),
                             temperature_.value(),
                             entropy_.value(),
                             q_mean_.value(),
                             dynamics_loss_.value(),
                             safety_loss_.value()};
  for (const Mean& t : terms_) row.push_back(t.value());
  row.push_back(static_cast<double>(velocity_.count) / seconds);
  row.push_back(static_cast<double>(critic_loss_.count) / seconds);
  row.push_back(counters.wall_seconds);
  *this = IntervalMetrics();
  shrinks_at_start_ = counters.shrinks;
  return row;
}

std::vector<double> IntervalMetrics::SaveState() const {
  std::vector<double> s = {kStateVersion, static_cast<double>(shrinks_at_start_)};
  auto add = [&s](const Mean& m) {
    s.push_back(m.sum);
    s.push_back(static_cast<double>(m.count));
  };
  for (const Mean* m :
       {&velocity_, &soft_limit_, &outside_, &episode_return_, &episode_length_, &critic_loss_, &actor_loss_,
        &penalty_, &temperature_, &entropy_, &q_mean_, &dynamics_loss_, &safety_loss_}) {
    add(*m);
  }
  s.push_back(static_cast<double>(terms_.size()));
  for (const Mean& m : terms_) add(m);
  s.push_back(static_cast<double>(dynamics_errors_.size()));
  s.insert(s.end(), dynamics_errors_.begin(), dynamics_errors_.end());
  return s;
}

void IntervalMetrics::RestoreState(const std::vector<double>& s) {
  size_t i = 0;
  auto next = [&]() {
    if (i >= s.size()) throw InputError("metrics state is truncated");
    return s[i++];
  };
  if (next() != kStateVersion) throw InputError("metrics state has another layout version");
  IntervalMetrics m;
  m.shrinks_at_start_ = static_cast<int64_t>(next());
  auto read = [&](Mean& mean) {
    mean.sum = next();
    mean.count = static_cast<int64_t>(next());
  };
  for (Mean* mean : {&m.velocity_, &m.soft_limit_, &m.outside_, &m.episode_return_, &m.episode_length_,
                     &m.critic_loss_, &m.actor_loss_, &m.penalty_, &m.temperature_, &m.entropy_, &m.q_mean_,
                     &m.dynamics_loss_, &m.safety_loss_}) {
    read(*mean);
  }
  if (static_cast<size_t>(next()) != m.terms_.size())
    throw InputError("metrics state has other reward terms");
  for (Mean& t : m.terms_) read(t);
  const size_t errors = static_cast<size_t>(next());
  for (size_t k = 0; k < errors; ++k) m.dynamics_errors_.push_back(next());
  if (i != s.size()) throw InputError("metrics state is longer than expected");
  *this = std::move(m);
}

}  // namespace aprl
