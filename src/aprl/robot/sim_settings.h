// Settings of the simulated Go1 (MuJoCo): scene, physics step, sensor latency and the random push.
// The push is the released code's perturbation (spec §1.8): a horizontal force on the trunk, re-drawn
// in direction every push_interval_steps control steps.
#pragma once

#include <string>

namespace aprl {

struct SimSettings {
  std::string scene = "assets/go1/scene_flat.xml";  // MJCF scene, relative to the source tree or absolute
  double physics_dt = 0.002;    // MuJoCo time step, s; the control period must be a multiple of it
  double sensor_latency = 0.0;  // s; every sensor field is this old when read (rounded to physics steps)
  double push_force_fraction = 0.05;  // push magnitude as a fraction of the body weight; 0 turns it off
  int push_interval_steps = 21;       // control steps between new push directions
  // Contact solver settings. The reference has 5 noslip passes, impratio 100 and Newton tolerance 1e-8 (at a
  // 5 ms step). At our 2 ms step, random targets, one core (bench/robot_bench.cc, same machine load), the
  // robot before this change took 8.3 ms of CPU per control step (121/s) and takes 2.6 ms (381/s) now: the
  // defaults below account for 2.7x of that, the lean MJCF and skipped sensor passes for the rest. Standing
  // 5 s in the nominal pose without the push: trunk 0.231 m with the reference's settings, 0.229 m with
  // these, the full body weight on the four feet and nothing else touching either way. What one noslip pass
  // gives up: loaded feet creep more, 5.9 mm in 4 s of quiet stance (a slow twist; 0.3 mm with the
  // reference's settings, 0.6 mm with 2 passes, which cost ~25% more time), and under the random push the
  // rear calves, which come down onto the ground with either, carry 21.6 N after 5 s instead of 8.5 N.
  //
  // MuJoCo noslip passes after the main solver. Without them the soft feet (solimp 0.015) roll and creep
  // apart while standing (trunk 1 cm lower after 5 s, calves on the ground, 93 of 118 N on the feet). A pass
  // costs ~1/4 of a physics step (the 5-D elliptic friction cones of the feet), plus the constraint
  // projection noslip needs (~1/6, once).
  int noslip_iterations = 1;
  // Ratio of frictional to normal contact impedance. It shapes the main solve, whose friction noslip then
  // corrects; its cost is in the Newton line search: 100 takes 3x the Newton time of 3. Below 3 the rear
  // calves settle within the 1 mm contact margin within 5 s of standing.
  double impratio = 3;
  // Newton solver tolerance (MuJoCo's default 1e-8). Against a converged solve on random-target states,
  // 1e-4 changes qacc by 2e-5 (relative, mean; 6e-4 max) and ends most solves after 1-2 iterations.
  double solver_tolerance = 1e-4;
  // The grass scenario's ground (robot/terrain.h); other scenes have no terrain elements and ignore these.
  int terrain_seed = 0;  // heights and patch frictions; fixed, so every run meets the same ground
  double terrain_friction_min = 0.5;  // patch sliding friction is uniform in [min, max]
  double terrain_friction_max = 1.0;
};

}  // namespace aprl
