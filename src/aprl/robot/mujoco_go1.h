// The simulated Go1: a MuJoCo scene with the joint PD controller, set-point interpolation, the random push
// and sensor latency of spec §1-§2, stepped the reference's way (mj_step2 then mj_step1 per substep).
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "aprl/core/random.h"
#include "aprl/robot/robot.h"
#include "aprl/robot/sim_settings.h"

namespace aprl {

class MujocoGo1 : public Robot {
 public:
  // Loads sim.scene, which must already be a path this process can open (callers resolve config paths
  // with ResolveDataPath). Throws InputError naming the file when it fails to load or lacks a Go1 element.
  // `seed` seeds the push directions.
  MujocoGo1(const SimSettings& sim, const RobotSettings& robot, uint64_t seed);

  // At rest in `pose` at the lowest contact-free height above the ground (spec §1.7), at the start
  // position, heading +x.
  RobotState Reset(const JointVector& pose) override;
  // Where the next resets place the trunk (x, y in m; the origin unless set): the evaluation puts the robot
  // back on its path here.
  void set_start_position(double x, double y) {
    start_x_ = x;
    start_y_ = y;
  }
  RobotState Act(const JointVector& target) override;
  double control_dt() const override { return robot_.control_dt; }
  std::optional<Eigen::Vector2d> ground_position() const override { return trunk_position().head<2>(); }
  // The motor board's side (the emulator): one physics step with `torque` applied, clipped to the actuator
  // limits (none on a pinned joint), no PD and no pushes; returns the reading after it.
  RobotState StepTorque(const JointVector& torque);

  double total_mass() const { return total_mass_; }  // kg
  Eigen::Vector3d trunk_position() const;            // m, world frame
  Eigen::Vector3d trunk_velocity_world() const;      // m/s of the trunk origin, world frame
  const mjModel* model() const { return model_.get(); }
  mjData* data() { return data_.get(); }
  const mjData* data() const { return data_.get(); }

  // PD set-point of the latest physics substep (after interpolation).
  const JointVector& set_point() const { return set_point_; }
  // Horizontal push force on the trunk now, N, world frame.
  Eigen::Vector3d push_force() const { return push_force_; }
  int substeps() const { return substeps_; }
  // The MuJoCo warnings raised since the last call, as text ("" when none). A warning such as a bad
  // acceleration means MuJoCo reset its own state mid-step: the step's transition is not physical.
  std::string TakeWarnings();
  int latency_steps() const { return latency_steps_; }
  // Called after every physics substep of Act (e.g. to draw video frames between control steps).
  void set_substep_hook(std::function<void()> hook) { substep_hook_ = std::move(hook); }
  // Whether joint j is pinned by the scene (a one-joint equality); its actuator then gets no torque.
  bool frozen(int j) const { return frozen_[j]; }

  // Everything that determines the future of the simulation, as a flat vector for checkpoints (valid after
  // Reset or Act, not after outside edits of data()); RestoreState into a robot built with the same
  // settings and scene continues bit for bit.
  std::vector<double> SaveState() const;
  // Throws InputError when `state` was saved from a different model or latency.
  void RestoreState(const std::vector<double>& state);

 private:
  struct ModelDeleter {
    void operator()(mjModel* m) const { mj_deleteModel(m); }
  };
  struct DataDeleter {
    void operator()(mjData* d) const { mj_deleteData(d); }
  };

  void LookUpElements();
  // Height of the ground (geom groups 0 and 1) under (x, y), from a vertical ray; 0 when nothing is hit.
  double GroundHeight(double x, double y);
  void UpdatePush();
  void ApplyPdTorque(const JointVector& set_point);
  // Appends the current sensor reading to the latency buffer.
  void Record();
  const RobotState& Delayed() const;
  // What a saved state must match: layout version, model sizes, latency ring size.
  std::vector<double> StateHeader() const;

  const SimSettings sim_;
  const RobotSettings robot_;
  std::unique_ptr<mjModel, ModelDeleter> model_;
  std::unique_ptr<mjData, DataDeleter> data_;
  int substeps_ = 1;
  int latency_steps_ = 0;
  double total_mass_ = 0;
  JointVector torque_limit_;

  // model addresses, joint order of go1_constants.h
  int trunk_body_ = -1;
  int root_qpos_ = -1;
  int root_dof_ = -1;
  std::array<int, kNumJoints> qpos_adr_{};
  std::array<int, mjNWARNING> warnings_seen_{};  // d->warning[i].number at the last TakeWarnings
  std::array<int, kNumJoints> dof_adr_{};
  std::array<int, kNumJoints> actuator_{};
  std::array<bool, kNumJoints> frozen_{};
  int quat_adr_ = -1;
  int gyro_adr_ = -1;
  int accelerometer_adr_ = -1;
  int velocimeter_adr_ = -1;
  std::array<int, kNumLegs> touch_adr_{};

  // controller and push state
  JointVector prev_target_ = JointVector::Zero();
  JointVector set_point_ = JointVector::Zero();
  double start_x_ = 0, start_y_ = 0;
  std::function<void()> substep_hook_;
  int push_counter_ = 0;
  Eigen::Vector3d push_force_ = Eigen::Vector3d::Zero();
  Rng push_rng_;

  // qpos as the latest mj_step1 / mj_forward found it: MuJoCo's kinematics renormalises the free joint's
  // quaternion in place, which is not idempotent in floating point, so a checkpoint stores the input
  std::vector<double> qpos_before_kinematics_;

  // ring of the latest latency_steps_ + 1 per-substep readings; next_ is where the next one goes
  std::vector<RobotState> readings_;
  int next_ = 0;
  int count_ = 0;
};

}  // namespace aprl
