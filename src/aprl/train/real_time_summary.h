// The counters of a real-time run as summary.json and state.json hold them: the driver's, the odometry
// stream's with the estimator's error against it, and the sum of a run's sessions.
#pragma once

#include <nlohmann/json.hpp>

#include "aprl/robot/go1/go1_driver.h"
#include "aprl/robot/go1/go1_real.h"
#include "aprl/robot/odometry_receiver.h"

namespace aprl {

nlohmann::json DriverJson(const DriverCounters& c);
// The stream's counters, `gaps` episodes ended for missing odometry, and the estimator's error.
nlohmann::json OdometryJson(const OdometryCounters& c, const EstimatorError& e, int64_t gaps);
// The timing of two sessions as one: counts add, the "_ms" figures (percentiles and maxima of a session)
// and the peak power keep the worse, the updates per step follow from the summed updates and steps; other
// numbers (the estimator's error) are the later session's.
nlohmann::json SumSessions(const nlohmann::json& before, const nlohmann::json& session);

}  // namespace aprl
