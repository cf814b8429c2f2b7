<!--
  Ramp (scenario "ramp"): an infinite plane inclined 5 degrees, rising along +x, so the evaluation path
  (+x from the origin) runs uphill. It is slippery: friction 0.4. The ramp's contact priority (2) is above
  the feet's (1), so foot contacts take the ramp's friction and condim; the torsional and rolling friction
  are the feet's. Angles in radians (go1.xml's compiler): 5 deg = 0.0872665 rad.
-->
<mujoco model="go1_ramp">
  <include file="go1.xml"/>
  <include file="scene_common.xml"/>

  <worldbody>
    <geom name="floor" type="plane" size="40 40 0.25" euler="0 -0.0872665 0" material="floor"
          friction="0.4 0.02 0.01" condim="6" priority="2" solimp="0.015 1 0.031"/>
  </worldbody>
</mujoco>
