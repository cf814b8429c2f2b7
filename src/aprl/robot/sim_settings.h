// Settings of the simulated Go1 (MuJoCo): scene, physics step, sensor latency and the random push.
// The push is the released code's perturbation (spec §1.8): a horizontal force on the trunk, re-drawn
// in direction every push_interval_steps control steps.
#pragma once

#include <string>

namespace aprl {

struct SimSettings {
  std::string scene = "assets/go1/scene_flat.xml";  // MJCF scene, relative to the source tree or absolute
  double physics_dt = 0.002;        // MuJoCo time step, s; the control period must be a multiple of it
  double sensor_latency = 0.0;      // s; every sensor field is this old when read (rounded to physics steps)
  double push_force_fraction = 0.05;  // push magnitude as a fraction of the body weight; 0 turns it off
  int push_interval_steps = 21;     // control steps between new push directions
  // MuJoCo noslip passes after the main solver, as in the reference. Without them the soft feet creep
  // apart while standing (trunk 1.5 cm lower after 5 s, calves on the ground), but steps run about 2x faster.
  int noslip_iterations = 5;
};

}  // namespace aprl
