<!--
  Flat ground (scenario "flat"): the Go1 on an infinite plane with MuJoCo's default contact parameters
  (friction 1 0.005 0.0001, condim 3), as in the reference's plain floor.
-->
<mujoco model="go1_flat">
  <include file="go1.xml"/>

  <visual>
    <headlight ambient="0.3 0.3 0.3" diffuse="0.5 0.5 0.5" specular="0 0 0"/>
    <global offwidth="1280" offheight="720"/>
  </visual>

  <asset>
    <texture name="sky" type="skybox" builtin="gradient" rgb1="0.45 0.6 0.8" rgb2="0.1 0.15 0.25"
             width="256" height="256"/>
    <texture name="checker" type="2d" builtin="checker" rgb1="0.35 0.4 0.45" rgb2="0.25 0.3 0.35"
             width="256" height="256"/>
    <material name="floor" texture="checker" texrepeat="20 20" reflectance="0.1"/>
  </asset>

  <worldbody>
    <light name="sun" pos="0 0 4" dir="0 0 -1" directional="true"/>
    <geom name="floor" type="plane" size="20 20 0.25" material="floor"
          friction="1 0.005 0.0001" condim="3"/>
  </worldbody>
</mujoco>
