#include "aprl/train/real_time_summary.h"

#include <algorithm>

namespace aprl {

nlohmann::json DriverJson(const DriverCounters& c) {
  nlohmann::json j;
  j["realtime"] = c.realtime;
  j["cycles"] = c.cycles;
  j["sent"] = c.sent;
  j["received"] = c.received.accepted;
  j["bad_crc"] = c.received.bad_crc;
  j["bad_header"] = c.received.bad_header;
  j["wrong_length"] = c.received.wrong_length;
  j["dropped"] = c.dropped;
  j["stale"] = c.stale;
  j["delay_p50_ms"] = c.delay_p50_ms;
  j["delay_p99_ms"] = c.delay_p99_ms;
  j["delay_max_ms"] = c.delay_max_ms;
  j["late_cycles"] = c.late_cycles;
  j["jitter_p50_ms"] = c.jitter_p50_ms;
  j["jitter_p99_ms"] = c.jitter_p99_ms;
  j["jitter_max_ms"] = c.jitter_max_ms;
  j["peak_power_w"] = c.peak_power_w;
  nlohmann::json interventions;
  for (size_t k = 0; k < c.interventions.count.size(); ++k)
    interventions[InterventionName(static_cast<Intervention>(k))] = c.interventions.count[k];
  j["interventions"] = interventions;
  return j;
}

nlohmann::json OdometryJson(const OdometryCounters& c, const EstimatorError& e, int64_t gaps) {
  nlohmann::json j;
  j["received"] = c.received;
  j["refused"] = c.refused;
  j["stale"] = c.stale;
  j["control_steps"] = c.taken;
  j["missing"] = c.missing;
  j["episodes_ended"] = gaps;
  j["age_p50_ms"] = c.age_p50_ms;
  j["age_p99_ms"] = c.age_p99_ms;
  j["age_max_ms"] = c.age_max_ms;
  nlohmann::json error;
  error["samples"] = e.samples;
  const Eigen::Vector3d bias = e.bias(), rmse = e.rmse();
  error["bias"] = {bias.x(), bias.y(), bias.z()};
  error["rmse"] = {rmse.x(), rmse.y(), rmse.z()};
  j["estimator_error_m_s"] = error;
  return j;
}

nlohmann::json SumSessions(const nlohmann::json& before, const nlohmann::json& session) {
  if (before.is_null()) return session;
  nlohmann::json sum = session;
  for (auto it = session.begin(); it != session.end(); ++it) {
    if (!before.contains(it.key())) continue;
    const nlohmann::json& old = before[it.key()];
    const std::string& key = it.key();
    if (it->is_object()) {
      sum[key] = SumSessions(old, *it);
    } else if (it->is_boolean()) {
      sum[key] = old.get<bool>() && it->get<bool>();
    } else if (key.ends_with("_ms") || key == "peak_power_w") {
      sum[key] = std::max(old.get<double>(), it->get<double>());
    } else if (it->is_number_integer()) {
      sum[key] = old.get<int64_t>() + it->get<int64_t>();
    }
  }
  if (sum.contains("learning_steps") && sum.contains("updates")) {
    const int64_t steps = sum["learning_steps"].get<int64_t>();
    sum["updates_per_step"] = steps > 0 ? static_cast<double>(sum["updates"].get<int64_t>()) / steps : 0.0;
  }
  return sum;
}

}  // namespace aprl
