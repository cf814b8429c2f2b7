<!--
  Flat ground (scenario "flat"): the Go1 on an infinite plane with MuJoCo's default contact parameters
  (friction 1 0.005 0.0001, condim 3), as in the reference's plain floor. The feet have the higher contact
  priority (go1.xml), so a foot contact takes the foot's friction 0.8 and condim 6, as in the reference.
-->
<mujoco model="go1_flat">
  <include file="go1.xml"/>
  <include file="scene_common.xml"/>

  <worldbody>
    <geom name="floor" type="plane" size="20 20 0.25" material="floor"
          friction="1 0.005 0.0001" condim="3"/>
  </worldbody>
</mujoco>
