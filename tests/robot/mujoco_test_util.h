// Helpers shared by the MuJoCo robot tests: the scene of the source tree and a check for engine warnings.
// Warnings (bad qacc, contact buffer full, ...) mean a test passed on a broken simulation, so they fail it.
#pragma once

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <string>

#include "aprl/robot/mujoco_go1.h"
#include "aprl/robot/sim_settings.h"

namespace aprl {

inline std::string SourcePath(const std::string& relative) {
  return std::string(APRL_SOURCE_DIR) + "/" + relative;
}

// Default simulator settings with the flat scene as an absolute path.
inline SimSettings FlatSim() {
  SimSettings sim;
  sim.scene = SourcePath("assets/go1/scene_flat.xml");
  return sim;
}

inline void ExpectNoMujocoWarnings(const mjData* d) {
  for (int i = 0; i < mjNWARNING; ++i) {
    EXPECT_EQ(d->warning[i].number, 0) << "MuJoCo warning " << i << " (mjtWarning) was raised";
  }
}

}  // namespace aprl
