<!--
  Frozen joint (scenario "frozen_joint"): flat ground, the rear-right thigh joint held at its nominal angle
  pi/4 (kNominalPose in go1_constants.h; tests/robot checks the two agree). A joint equality with one joint
  pins it to polycoef[0]; the stiff solref (MuJoCo's shortest, 2 physics steps) and impedance near 1 keep it
  within 1e-3 rad under the robot's weight. MujocoGo1 sends no torque to a pinned joint's actuator: the
  motor ignores its commands, as the paper's frozen motor does.
-->
<mujoco model="go1_frozen_joint">
  <include file="scene_flat.xml"/>

  <equality>
    <joint name="frozen_RR_thigh" joint1="RR_thigh" polycoef="0.7853981633974483 0 0 0 0"
           solref="0.004 1" solimp="0.999 0.9999 0.001"/>
  </equality>
</mujoco>
