<!--
  Mattress (scenario "mattress"): a 5 cm compliant layer on rigid ground. The layer's top is z = 0; its
  contact is soft over the whole 5 cm (solimp width 0.05, time constant 30 ms) so that the feet of the
  standing robot sink 2-4 cm (2.7 cm front, 3.3 cm rear; tests/robot measures it), against 1.6-1.8 cm into
  flat ground with the feet's own soft contact. Its priority (2) is above the feet's, so its solref and
  solimp govern the contact; friction and condim are the feet's values. Under the layer, at z = -0.05, is
  the rigid floor.
-->
<mujoco model="go1_mattress">
  <include file="go1.xml"/>
  <include file="scene_common.xml"/>

  <worldbody>
    <geom name="mattress" type="plane" size="40 40 0.25" material="mattress" priority="2"
          friction="0.8 0.02 0.01" condim="6" solref="0.03 1" solimp="0.05 0.9 0.05"/>
    <geom name="floor" type="plane" pos="0 0 -0.05" size="40 40 0.25" material="floor"/>
  </worldbody>
</mujoco>
