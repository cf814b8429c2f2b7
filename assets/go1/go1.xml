<!--
  Unitree Go1 for aprl, written from the figures in spec/reference_behaviour.md §1 (bodies, inertias, joints,
  contact parameters). Every shape is a primitive, and each collision geom is also the visible shape (group 2);
  the only visual-only geom (contype/conaffinity 0) is the head's front plate. There are no look-alike visual
  copies because MuJoCo 2.2.2's collision driver walks every geom pair of two nearby bodies, visual ones
  included: the copies cost 4% of a physics step. The trunk is the free body itself, so trunk z is the free
  joint's z.
  Scenes include this file and add the ground (scene_flat.xml and the other scene_*.xml).
  Hip, thigh and calf inertias are used in their body frames (the spec lists an inertial quat for the
  trunk only); the masses, COMs and diagonal inertias are the spec's.
-->
<mujoco model="go1">
  <compiler angle="radian" autolimits="true"/>

  <!-- MujocoGo1 overwrites timestep, impratio, tolerance and noslip_iterations from sim.physics_dt,
       sim.impratio, sim.solver_tolerance and sim.noslip_iterations; the values here are those defaults.
       Elliptic cones and noslip are the reference's contact model (it has impratio 100, Newton tolerance
       1e-8 and 5 noslip passes at a 5 ms step): without noslip the soft foot solimp lets the feet roll and
       creep under a standing robot. At our 2 ms step one noslip pass holds the unpushed stance nearly as
       well as five (trunk 0.229 vs 0.231 m after 5 s, full body weight on the feet) and, with impratio 3
       and tolerance 1e-4, the step is 3x cheaper (src/aprl/robot/sim_settings.h has the numbers and the
       cost). The sparse Jacobian is about 1.7x faster than dense for this model. -->
  <option timestep="0.002" cone="elliptic" impratio="3" tolerance="1e-4" jacobian="sparse"
          noslip_iterations="1" noslip_tolerance="0"/>

  <default>
    <default class="go1">
      <geom friction="0.6" margin="0.001" condim="1"/>
      <joint limited="true" damping="2" armature="0.01" frictionloss="0.2"/>
      <motor ctrllimited="true" gear="1"/>
      <default class="abduction">
        <joint axis="1 0 0" range="-1.047 1.047" damping="1"/>
        <motor ctrlrange="-23.7 23.7"/>
      </default>
      <default class="hip">
        <joint axis="0 1 0" range="-0.663 2.966"/>
        <motor ctrlrange="-23.7 23.7"/>
      </default>
      <default class="knee">
        <joint axis="0 1 0" range="-2.721 -0.837"/>
        <motor ctrlrange="-35.55 35.55"/>
      </default>
      <default class="collision">
        <geom group="2" rgba="0.15 0.15 0.17 1"/>
        <default class="cover">
          <geom rgba="0.75 0.75 0.78 1"/>
        </default>
      </default>
      <default class="visual">
        <geom contype="0" conaffinity="0" group="2" rgba="0.05 0.05 0.05 1"/>
      </default>
      <default class="foot">
        <geom type="sphere" size="0.023" pos="0 0 -0.213" priority="1" condim="6"
              friction="0.8 0.02 0.01" solimp="0.015 1 0.031" group="2"
              rgba="0.15 0.15 0.17 1"/>
        <site type="sphere" size="0.023" pos="0 0 -0.213" group="4"/>
      </default>
    </default>
  </default>

  <worldbody>
    <body name="trunk" pos="0 0 0.325" childclass="go1">
      <freejoint name="root"/>
      <inertial pos="0.0116053 0.00442221 0.000106692" quat="0.0111438 0.707126 -0.00935374 0.706938"
                mass="4.801" diaginertia="0.0447997 0.0366257 0.0162187"/>
      <site name="imu" pos="0 0 0" size="0.01" group="4"/>
      <camera name="track" mode="trackcom" pos="0 -1.2 0.3" xyaxes="1 0 0 0 0.25 1"/>
      <!-- body, head (front sensor housing) and tail cover between the hips -->
      <geom name="trunk" class="cover" type="box" size="0.125 0.04 0.057"/>
      <geom name="head" class="cover" type="box" pos="0.19 0 0.005" size="0.065 0.04 0.045"/>
      <geom name="tail" class="cover" type="box" pos="-0.16 0 0.005" size="0.035 0.04 0.045"/>
      <geom class="visual" type="box" pos="0.256 0 0.01" size="0.002 0.03 0.02"/>

      <body name="FR_hip" pos="0.1881 -0.04675 0">
        <inertial pos="-0.00406411 -0.0193463 4.50733e-06" mass="0.679292"
                  diaginertia="0.00131334 0.00122648 0.000728484"/>
        <joint name="FR_hip" class="abduction"/>
        <geom name="FR_hip" class="collision" type="cylinder" size="0.046" fromto="0 -0.025 0 0 -0.065 0"/>
        <body name="FR_thigh" pos="0 -0.08 0">
          <inertial pos="-0.003468 0.018947 -0.032736" mass="0.898919"
                    diaginertia="0.00542178 0.00514246 0.000998869"/>
          <joint name="FR_thigh" class="hip"/>
          <geom name="FR_thigh" class="collision" type="capsule" size="0.015" fromto="0 0 -0.02 0 0 -0.195"/>
          <body name="FR_calf" pos="0 0 -0.213">
            <inertial pos="0.00455603 0.0009473 -0.147239" mass="0.218015"
                      diaginertia="0.00399678 0.00398122 3.99428e-05"/>
            <joint name="FR_calf" class="knee"/>
            <geom name="FR_calf" class="collision" type="capsule" size="0.01" fromto="0 0 -0.01 0 0 -0.19"/>
            <geom name="FR_foot" class="foot"/>
            <site name="FR_foot" class="foot"/>
          </body>
        </body>
      </body>

      <body name="FL_hip" pos="0.1881 0.04675 0">
        <inertial pos="-0.00406411 0.0193463 4.50733e-06" mass="0.679292"
                  diaginertia="0.00131334 0.00122648 0.000728484"/>
        <joint name="FL_hip" class="abduction"/>
        <geom name="FL_hip" class="collision" type="cylinder" size="0.046" fromto="0 0.025 0 0 0.065 0"/>
        <body name="FL_thigh" pos="0 0.08 0">
          <inertial pos="-0.003468 -0.018947 -0.032736" mass="0.898919"
                    diaginertia="0.00542178 0.00514246 0.000998869"/>
          <joint name="FL_thigh" class="hip"/>
          <geom name="FL_thigh" class="collision" type="capsule" size="0.015" fromto="0 0 -0.02 0 0 -0.195"/>
          <body name="FL_calf" pos="0 0 -0.213">
            <inertial pos="0.00455603 0.0009473 -0.147239" mass="0.218015"
                      diaginertia="0.00399678 0.00398122 3.99428e-05"/>
            <joint name="FL_calf" class="knee"/>
            <geom name="FL_calf" class="collision" type="capsule" size="0.01" fromto="0 0 -0.01 0 0 -0.19"/>
            <geom name="FL_foot" class="foot"/>
            <site name="FL_foot" class="foot"/>
          </body>
        </body>
      </body>

      <body name="RR_hip" pos="-0.1881 -0.04675 0">
        <inertial pos="0.00406411 -0.0193463 4.50733e-06" mass="0.679292"
                  diaginertia="0.00131334 0.00122648 0.000728484"/>
        <joint name="RR_hip" class="abduction"/>
        <geom name="RR_hip" class="collision" type="cylinder" size="0.046" fromto="0 -0.025 0 0 -0.065 0"/>
        <body name="RR_thigh" pos="0 -0.08 0">
          <inertial pos="-0.003468 0.018947 -0.032736" mass="0.898919"
                    diaginertia="0.00542178 0.00514246 0.000998869"/>
          <joint name="RR_thigh" class="hip"/>
          <geom name="RR_thigh" class="collision" type="capsule" size="0.015" fromto="0 0 -0.02 0 0 -0.195"/>
          <body name="RR_calf" pos="0 0 -0.213">
            <inertial pos="0.00455603 0.0009473 -0.147239" mass="0.218015"
                      diaginertia="0.00399678 0.00398122 3.99428e-05"/>
            <joint name="RR_calf" class="knee"/>
            <geom name="RR_calf" class="collision" type="capsule" size="0.01" fromto="0 0 -0.01 0 0 -0.19"/>
            <geom name="RR_foot" class="foot"/>
            <site name="RR_foot" class="foot"/>
          </body>
        </body>
      </body>

      <body name="RL_hip" pos="-0.1881 0.04675 0">
        <inertial pos="0.00406411 0.0193463 4.50733e-06" mass="0.679292"
                  diaginertia="0.00131334 0.00122648 0.000728484"/>
        <joint name="RL_hip" class="abduction"/>
        <geom name="RL_hip" class="collision" type="cylinder" size="0.046" fromto="0 0.025 0 0 0.065 0"/>
        <body name="RL_thigh" pos="0 0.08 0">
          <inertial pos="-0.003468 -0.018947 -0.032736" mass="0.898919"
                    diaginertia="0.00542178 0.00514246 0.000998869"/>
          <joint name="RL_thigh" class="hip"/>
          <geom name="RL_thigh" class="collision" type="capsule" size="0.015" fromto="0 0 -0.02 0 0 -0.195"/>
          <body name="RL_calf" pos="0 0 -0.213">
            <inertial pos="0.00455603 0.0009473 -0.147239" mass="0.218015"
                      diaginertia="0.00399678 0.00398122 3.99428e-05"/>
            <joint name="RL_calf" class="knee"/>
            <geom name="RL_calf" class="collision" type="capsule" size="0.01" fromto="0 0 -0.01 0 0 -0.19"/>
            <geom name="RL_foot" class="foot"/>
            <site name="RL_foot" class="foot"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <!-- The trunk never touches a thigh or a calf: with these exclusions lifted, 6000 control steps of random
       joint targets (uniform over the joint ranges, ±1 rad and ±0.3 rad around the nominal pose; 91 falls)
       gave no such contact on any of 150 000 substeps, against 365 leg-leg contacts, and tests/robot checks
       it again. The trunk's bounding sphere overlaps every leg body, so MuJoCo would test these pairs on
       every substep: excluding them saves 3% of a physics step. Leg-leg contacts do happen and stay. -->
  <contact>
    <exclude body1="trunk" body2="FR_thigh"/>
    <exclude body1="trunk" body2="FR_calf"/>
    <exclude body1="trunk" body2="FL_thigh"/>
    <exclude body1="trunk" body2="FL_calf"/>
    <exclude body1="trunk" body2="RR_thigh"/>
    <exclude body1="trunk" body2="RR_calf"/>
    <exclude body1="trunk" body2="RL_thigh"/>
    <exclude body1="trunk" body2="RL_calf"/>
  </contact>

  <!-- Actuator order = action and observation order: FR, FL, RR, RL; hip, thigh, calf. -->
  <actuator>
    <motor name="FR_hip" joint="FR_hip" class="abduction"/>
    <motor name="FR_thigh" joint="FR_thigh" class="hip"/>
    <motor name="FR_calf" joint="FR_calf" class="knee"/>
    <motor name="FL_hip" joint="FL_hip" class="abduction"/>
    <motor name="FL_thigh" joint="FL_thigh" class="hip"/>
    <motor name="FL_calf" joint="FL_calf" class="knee"/>
    <motor name="RR_hip" joint="RR_hip" class="abduction"/>
    <motor name="RR_thigh" joint="RR_thigh" class="hip"/>
    <motor name="RR_calf" joint="RR_calf" class="knee"/>
    <motor name="RL_hip" joint="RL_hip" class="abduction"/>
    <motor name="RL_thigh" joint="RL_thigh" class="hip"/>
    <motor name="RL_calf" joint="RL_calf" class="knee"/>
  </actuator>

  <sensor>
    <framequat name="imu_orientation" objtype="site" objname="imu"/>
    <gyro name="imu_gyro" site="imu"/>
    <accelerometer name="imu_accelerometer" site="imu"/>
    <velocimeter name="imu_velocimeter" site="imu"/>
    <touch name="FR_foot_touch" site="FR_foot"/>
    <touch name="FL_foot_touch" site="FL_foot"/>
    <touch name="RR_foot_touch" site="RR_foot"/>
    <touch name="RL_foot_touch" site="RL_foot"/>
  </sensor>
</mujoco>
