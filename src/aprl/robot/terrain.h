// The grass scenario's ground, regenerated from a seed: smooth bumps on every height field named
// "terrain_*" and a friction per geom named "terrain_patch_*" (assets/go1/scene_grass.xml). Scenes without
// such elements are left as they are.
#pragma once

#include <mujoco/mujoco.h>

#include <cstdint>

namespace aprl {

struct TerrainSettings {
  uint64_t seed = 0;          // the same seed gives the same ground, whatever the run's seed
  double friction_min = 0.5;  // sliding friction of the patches is uniform in [min, max]
  double friction_max = 1.0;
};

// Writes heights (in [0, 1] of each field's size[2], continuous across neighbouring tiles and fading to 0
// within 0.5 m of the terrain's outer edge) and patch frictions into `model`. Returns the number of
// height fields filled.
int GenerateTerrain(mjModel* model, const TerrainSettings& settings);

}  // namespace aprl
