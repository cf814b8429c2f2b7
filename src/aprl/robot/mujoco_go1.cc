#include "aprl/robot/mujoco_go1.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "aprl/core/error.h"
#include "aprl/robot/terrain.h"

namespace aprl {
namespace {

// The reference computes the push from g = 9.81 whatever the model's gravity (spec §1.8).
constexpr double kPushGravity = 9.81;

// The reference searches freejoint z = 0, 0.01, ... with the trunk 0.125 m above its freejoint; starting
// at 0.005 puts our trunk on the same grid, so reset heights match (0.325 m for the nominal pose).
constexpr double kResetSearchStart = 0.005;
constexpr double kResetSearchStep = 0.01;
constexpr int kResetSearchMaxSteps = 1000;
constexpr double kGroundRayHeight = 100.0;  // m, where the ray that finds the ground starts

constexpr double kStateVersion = 1;
// Doubles per RobotState in SaveState: 3 joint vectors, quaternion, 3 vectors, foot forces, time.
constexpr int kReadingSize = 3 * kNumJoints + 4 + 3 * 3 + kNumLegs + 1;

class StateWriter {
 public:
  explicit StateWriter(std::vector<double>& out) : out_(out) {}
  void Put(double v) { out_.push_back(v); }
  void Put(const double* v, int n) { out_.insert(out_.end(), v, v + n); }
  template <typename Derived>
  void Put(const Eigen::DenseBase<Derived>& v) {
    for (Eigen::Index i = 0; i < v.size(); ++i) out_.push_back(v(i));
  }
  // uint64 in two exactly representable halves: a bit-cast double could be a NaN that text formats lose.
  void PutU64(uint64_t v) {
    Put(static_cast<double>(v >> 32));
    Put(static_cast<double>(v & 0xFFFFFFFFull));
  }

 private:
  std::vector<double>& out_;
};

class StateReader {
 public:
  explicit StateReader(const std::vector<double>& in) : in_(in) {}
  double Get() { return in_.at(pos_++); }
  void Get(double* v, int n) {
    for (int i = 0; i < n; ++i) v[i] = Get();
  }
  template <typename Derived>
  void Get(Eigen::DenseBase<Derived>& v) {
    for (Eigen::Index i = 0; i < v.size(); ++i) v(i) = Get();
  }
  uint64_t GetU64() {
    const auto high = static_cast<uint64_t>(Get());
    return (high << 32) | static_cast<uint64_t>(Get());
  }
  bool done() const { return pos_ == in_.size(); }

 private:
  const std::vector<double>& in_;
  size_t pos_ = 0;
};

void PutReading(StateWriter& w, const RobotState& s) {
  w.Put(s.joint_position);
  w.Put(s.joint_velocity);
  w.Put(s.joint_torque);
  w.Put(s.orientation);
  w.Put(s.gyro);
  w.Put(s.accelerometer);
  w.Put(s.body_velocity);
  w.Put(s.foot_force);
  w.Put(s.time);
}

void GetReading(StateReader& r, RobotState& s) {
  r.Get(s.joint_position);
  r.Get(s.joint_velocity);
  r.Get(s.joint_torque);
  r.Get(s.orientation);
  r.Get(s.gyro);
  r.Get(s.accelerometer);
  r.Get(s.body_velocity);
  r.Get(s.foot_force);
  s.time = r.Get();
}

}  // namespace

MujocoGo1::MujocoGo1(const SimSettings& sim, const RobotSettings& robot, uint64_t seed)
    : sim_(sim), robot_(robot), push_rng_(seed, "push") {
  std::array<char, 1000> error{};
  model_.reset(mj_loadXML(sim_.scene.c_str(), nullptr, error.data(), static_cast<int>(error.size())));
  if (!model_) {
    throw InputError("cannot load the MuJoCo scene '" + sim_.scene + "': " + std::string(error.data()));
  }
  if (!(sim_.physics_dt > 0)) throw InputError("sim.physics_dt must be positive");
  model_->opt.timestep = sim_.physics_dt;
  if (sim_.noslip_iterations < 0) throw InputError("sim.noslip_iterations must not be negative");
  model_->opt.noslip_iterations = sim_.noslip_iterations;
  if (!(sim_.impratio > 0)) throw InputError("sim.impratio must be positive");
  model_->opt.impratio = sim_.impratio;
  if (!(sim_.solver_tolerance >= 0)) throw InputError("sim.solver_tolerance must not be negative");
  model_->opt.tolerance = sim_.solver_tolerance;
  const double ratio = robot_.control_dt / sim_.physics_dt;
  substeps_ = static_cast<int>(std::lround(ratio));
  if (substeps_ < 1 || std::abs(ratio - substeps_) > 1e-6 * ratio) {
    throw InputError("robot.control_dt = " + std::to_string(robot_.control_dt) +
                     " must be a multiple of sim.physics_dt = " + std::to_string(sim_.physics_dt));
  }
  latency_steps_ = static_cast<int>(std::lround(sim_.sensor_latency / sim_.physics_dt));
  readings_.resize(latency_steps_ + 1);
  for (int j = 0; j < kNumJoints; ++j) {
    torque_limit_[j] = robot_.actuator_torque_limit[j % 3] * robot_.power_protect_factor;
  }
  if (!(sim_.terrain_friction_min > 0 && sim_.terrain_friction_min <= sim_.terrain_friction_max)) {
    throw InputError("sim.terrain_friction_min = " + std::to_string(sim_.terrain_friction_min) +
                     " must be above 0 and at most sim.terrain_friction_max = " +
                     std::to_string(sim_.terrain_friction_max) + "; swap or change them");
  }
  GenerateTerrain(model_.get(), {static_cast<uint64_t>(sim_.terrain_seed), sim_.terrain_friction_min,
                                 sim_.terrain_friction_max});
  data_.reset(mj_makeData(model_.get()));
  qpos_before_kinematics_.resize(model_->nq);
  LookUpElements();
  total_mass_ = mj_getTotalmass(model_.get());
  // a robot is always in a valid state, so it can be rendered or inspected before the first episode
  Reset(NominalPose());
}

void MujocoGo1::LookUpElements() {
  const mjModel* m = model_.get();
  const auto fail = [this](const std::string& what) {
    throw InputError("the MuJoCo scene '" + sim_.scene + "' has no " + what);
  };
  trunk_body_ = mj_name2id(m, mjOBJ_BODY, "trunk");
  if (trunk_body_ < 0) fail("body 'trunk'");
  const int root = m->body_jntadr[trunk_body_];
  if (root < 0 || m->jnt_type[root] != mjJNT_FREE) fail("free joint on body 'trunk'");
  root_qpos_ = m->jnt_qposadr[root];
  root_dof_ = m->jnt_dofadr[root];

  for (int j = 0; j < kNumJoints; ++j) {
    const std::string name = JointName(j);
    const int joint = mj_name2id(m, mjOBJ_JOINT, name.c_str());
    if (joint < 0 || m->jnt_type[joint] != mjJNT_HINGE) fail("hinge joint '" + name + "'");
    const int actuator = mj_name2id(m, mjOBJ_ACTUATOR, name.c_str());
    if (actuator < 0 || m->actuator_trntype[actuator] != mjTRN_JOINT ||
        m->actuator_trnid[2 * actuator] != joint) {
      fail("actuator '" + name + "' driving joint '" + name + "'");
    }
    for (int e = 0; e < m->neq; ++e) {
      if (m->eq_type[e] == mjEQ_JOINT && m->eq_active[e] && m->eq_obj1id[e] == joint && m->eq_obj2id[e] < 0) {
        frozen_[j] = true;
      }
    }
    qpos_adr_[j] = m->jnt_qposadr[joint];
    dof_adr_[j] = m->jnt_dofadr[joint];
    actuator_[j] = actuator;
  }

  const auto sensor = [&](const std::string& name, mjtSensor type) {
    const int id = mj_name2id(m, mjOBJ_SENSOR, name.c_str());
    if (id < 0 || m->sensor_type[id] != type) fail("sensor '" + name + "' of the expected type");
    return m->sensor_adr[id];
  };
  quat_adr_ = sensor("imu_orientation", mjSENS_FRAMEQUAT);
  gyro_adr_ = sensor("imu_gyro", mjSENS_GYRO);
  accelerometer_adr_ = sensor("imu_accelerometer", mjSENS_ACCELEROMETER);
  velocimeter_adr_ = sensor("imu_velocimeter", mjSENS_VELOCIMETER);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    touch_adr_[leg] = sensor(std::string(kLegNames[leg]) + "_foot_touch", mjSENS_TOUCH);
  }
}

std::string MujocoGo1::TakeWarnings() {
  std::string text;
  for (int i = 0; i < mjNWARNING; ++i) {
    const int count = data_->warning[i].number;
    if (count > warnings_seen_[i]) {
      text += (text.empty() ? "" : "; ") + std::string(mju_warningText(i, data_->warning[i].lastinfo));
    }
    warnings_seen_[i] = count;
  }
  return text;
}

double MujocoGo1::GroundHeight(double x, double y) {
  const mjModel* m = model_.get();
  mjData* d = data_.get();
  mj_resetData(m, d);
  mj_kinematics(m, d);
  const mjtNum from[3] = {x, y, kGroundRayHeight}, down[3] = {0, 0, -1};
  const mjtByte ground_groups[mjNGROUP] = {1, 1, 0, 0, 0, 0};  // the robot's geoms are in group 2
  int geom = -1;
  const mjtNum distance = mj_ray(m, d, from, down, ground_groups, 1, -1, &geom);
  return distance >= 0 ? kGroundRayHeight - distance : 0.0;
}

RobotState MujocoGo1::Reset(const JointVector& pose) {
  const mjModel* m = model_.get();
  mjData* d = data_.get();
  // The search starts from the ground under the start, so on uneven or sloped ground it still only climbs
  // (on flat ground at z = 0 the heights are those of the reference's grid).
  const double ground = GroundHeight(start_x_, start_y_);
  for (int i = 0;; ++i) {
    if (i == kResetSearchMaxSteps) {
      throw InputError("the MuJoCo scene '" + sim_.scene + "' has no contact-free height for the reset pose");
    }
    mj_resetData(m, d);
    d->qpos[root_qpos_] = start_x_;
    d->qpos[root_qpos_ + 1] = start_y_;
    d->qpos[root_qpos_ + 2] = ground + kResetSearchStart + kResetSearchStep * i;  // quaternion identity
    for (int j = 0; j < kNumJoints; ++j) d->qpos[qpos_adr_[j]] = pose[j];
    std::copy(d->qpos, d->qpos + m->nq, qpos_before_kinematics_.begin());
    mj_forward(m, d);
    if (d->ncon == 0) break;
  }
  prev_target_ = pose;
  set_point_ = pose;
  push_counter_ = 0;
  push_force_.setZero();
  next_ = 0;
  count_ = 0;
  Record();
  TakeWarnings();  // mj_resetData cleared the counts
  return Delayed();
}

RobotState MujocoGo1::Act(const JointVector& target) {
  if (!target.allFinite()) throw std::invalid_argument("MujocoGo1::Act: target is not finite");
  mjModel* m = model_.get();
  mjData* d = data_.get();
  UpdatePush();
  for (int k = 0; k < substeps_; ++k) {
    const double p = std::min(robot_.interpolation_fraction * (k + 1) / substeps_, 1.0);
    set_point_ = prev_target_ + p * (target - prev_target_);
    ApplyPdTorque(set_point_);
    // Without latency only the last substep's reading is ever returned, so the others skip the sensors
    // (2% of a step). Sensors never feed back into the dynamics: the motion stays bit for bit the same.
    const bool record = latency_steps_ > 0 || k == substeps_ - 1;
    if (record) {
      m->opt.disableflags &= ~mjDSBL_SENSOR;
    } else {
      m->opt.disableflags |= mjDSBL_SENSOR;
    }
    // step2 then step1 (the reference's legacy step) leaves position and velocity sensors current
    mj_step2(m, d);
    if (k == substeps_ - 1) std::copy(d->qpos, d->qpos + m->nq, qpos_before_kinematics_.begin());
    mj_step1(m, d);
    if (record) Record();
    if (substep_hook_) substep_hook_();
  }
  prev_target_ = target;
  return Delayed();
}

RobotState MujocoGo1::StepTorque(const JointVector& torque) {
  if (!torque.allFinite()) throw std::invalid_argument("MujocoGo1::StepTorque: torque is not finite");
  mjModel* m = model_.get();
  mjData* d = data_.get();
  for (int j = 0; j < kNumJoints; ++j) {
    const double limit = robot_.actuator_torque_limit[j % 3];
    d->ctrl[actuator_[j]] = frozen_[j] ? 0.0 : std::clamp(torque[j], -limit, limit);
  }
  m->opt.disableflags &= ~mjDSBL_SENSOR;
  mj_step2(m, d);
  mj_step1(m, d);
  Record();
  return Delayed();
}

void MujocoGo1::UpdatePush() {
  if (push_counter_ > sim_.push_interval_steps - 1) {
    push_counter_ = 0;
    if (sim_.push_force_fraction > 0) {
      const double theta = push_rng_.Uniform(0.0, 2.0 * std::numbers::pi);
      const double magnitude = sim_.push_force_fraction * total_mass_ * kPushGravity;
      push_force_ = magnitude * Eigen::Vector3d(std::cos(theta), std::sin(theta), 0.0);
    }
  }
  double* force = data_->xfrc_applied + 6 * trunk_body_;
  for (int i = 0; i < 3; ++i) force[i] = push_force_[i];
  ++push_counter_;
}

void MujocoGo1::ApplyPdTorque(const JointVector& set_point) {
  mjData* d = data_.get();
  for (int j = 0; j < kNumJoints; ++j) {
    const double tau = robot_.kp * (set_point[j] - d->qpos[qpos_adr_[j]]) - robot_.kd * d->qvel[dof_adr_[j]];
    d->ctrl[actuator_[j]] = frozen_[j] ? 0.0 : std::clamp(tau, -torque_limit_[j], torque_limit_[j]);
  }
}

void MujocoGo1::Record() {
  const mjData* d = data_.get();
  const double* s = d->sensordata;
  RobotState& r = readings_[next_];
  for (int j = 0; j < kNumJoints; ++j) {
    r.joint_position[j] = d->qpos[qpos_adr_[j]];
    r.joint_velocity[j] = d->qvel[dof_adr_[j]];
    // what MuJoCo applied, so an MJCF ctrlrange tighter than the PD clip shows too
    r.joint_torque[j] = d->actuator_force[actuator_[j]];
  }
  r.orientation = Eigen::Map<const Eigen::Vector4d>(s + quat_adr_);
  r.gyro = Eigen::Map<const Eigen::Vector3d>(s + gyro_adr_);
  r.accelerometer = Eigen::Map<const Eigen::Vector3d>(s + accelerometer_adr_);
  r.body_velocity = Eigen::Map<const Eigen::Vector3d>(s + velocimeter_adr_);
  for (int leg = 0; leg < kNumLegs; ++leg) r.foot_force[leg] = s[touch_adr_[leg]];
  r.time = d->time;
  const int capacity = static_cast<int>(readings_.size());
  next_ = (next_ + 1) % capacity;
  count_ = std::min(count_ + 1, capacity);
}

const RobotState& MujocoGo1::Delayed() const {
  const int capacity = static_cast<int>(readings_.size());
  const int age = std::min(latency_steps_, count_ - 1);
  return readings_[(next_ - 1 - age + 2 * capacity) % capacity];
}

Eigen::Vector3d MujocoGo1::trunk_position() const {
  return Eigen::Map<const Eigen::Vector3d>(data_->xpos + 3 * trunk_body_);
}

Eigen::Vector3d MujocoGo1::trunk_velocity_world() const {
  // a free joint's linear velocity is the body origin's, in world coordinates
  return Eigen::Map<const Eigen::Vector3d>(data_->qvel + root_dof_);
}

std::vector<double> MujocoGo1::StateHeader() const {
  const mjModel* m = model_.get();
  return {kStateVersion,
          static_cast<double>(m->nq),
          static_cast<double>(m->nv),
          static_cast<double>(m->na),
          static_cast<double>(m->nu),
          static_cast<double>(m->nbody),
          static_cast<double>(readings_.size())};
}

std::vector<double> MujocoGo1::SaveState() const {
  const mjModel* m = model_.get();
  const mjData* d = data_.get();
  std::vector<double> out = StateHeader();
  StateWriter w(out);
  w.Put(d->time);
  w.Put(qpos_before_kinematics_.data(), m->nq);
  w.Put(d->qvel, m->nv);
  w.Put(d->act, m->na);
  w.Put(d->ctrl, m->nu);
  w.Put(d->qacc_warmstart, m->nv);
  w.Put(d->qfrc_applied, m->nv);
  w.Put(d->xfrc_applied, 6 * m->nbody);
  w.Put(prev_target_);
  w.Put(set_point_);
  w.Put(push_counter_);
  w.Put(push_force_);
  for (const uint64_t s : push_rng_.state()) w.PutU64(s);
  w.Put(next_);
  w.Put(count_);
  for (const RobotState& r : readings_) PutReading(w, r);
  return out;
}

void MujocoGo1::RestoreState(const std::vector<double>& state) {
  const mjModel* m = model_.get();
  mjData* d = data_.get();
  const std::vector<double> header = StateHeader();
  const size_t expected = header.size() + 1 + m->nq + 3 * m->nv + m->na + m->nu + 6 * m->nbody +
                          2 * kNumJoints + 1 + 3 + 8 + 2 + readings_.size() * kReadingSize;
  if (state.size() != expected || !std::equal(header.begin(), header.end(), state.begin())) {
    throw InputError("the saved simulator state does not fit scene '" + sim_.scene +
                     "' with this sensor latency (saved from another model or setting)");
  }
  StateReader r(state);
  for (size_t i = 0; i < header.size(); ++i) r.Get();
  d->time = r.Get();
  r.Get(qpos_before_kinematics_.data(), m->nq);
  std::copy(qpos_before_kinematics_.begin(), qpos_before_kinematics_.end(), d->qpos);
  r.Get(d->qvel, m->nv);
  r.Get(d->act, m->na);
  r.Get(d->ctrl, m->nu);
  r.Get(d->qacc_warmstart, m->nv);
  r.Get(d->qfrc_applied, m->nv);
  r.Get(d->xfrc_applied, 6 * m->nbody);
  r.Get(prev_target_);
  r.Get(set_point_);
  push_counter_ = static_cast<int>(r.Get());
  r.Get(push_force_);
  Rng::State rng;
  for (uint64_t& s : rng) s = r.GetU64();
  push_rng_.set_state(rng);
  next_ = static_cast<int>(r.Get());
  count_ = static_cast<int>(r.Get());
  for (RobotState& reading : readings_) GetReading(r, reading);
  // recomputes what the last mj_step1 did (renormalising the quaternion the same way); unlike mj_forward
  // it leaves qacc_warmstart as saved
  mj_step1(m, d);
  TakeWarnings();  // the counts are not part of the state
}

}  // namespace aprl
