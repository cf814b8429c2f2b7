<!--
  What every scene shares besides the robot: lighting, sky, ground materials and the offscreen buffer that
  `aprl render` draws into. Scenes include go1.xml and this file, then add their ground.
-->
<mujoco model="go1_scene_common">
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
    <material name="mattress" rgba="0.55 0.6 0.75 1"/>
    <material name="grass" rgba="0.3 0.5 0.22 1"/>
  </asset>

  <worldbody>
    <light name="sun" pos="0 0 4" dir="0 0 -1" directional="true"/>
  </worldbody>
</mujoco>
