<!--
  Grass (scenario "grass"): uneven ground of up to 4 cm with friction that varies from patch to patch,
  over x in [-2, 18] m and y in [-5, 5] m (200 tiles of 1 m). Written by
  tools/make_grass_scene.py; the heights and frictions come from sim.terrain_seed at load time. Outside
  the area, 1 cm lower, is flat ground (the bumps fade to zero at the area's edge).
-->
<mujoco model="go1_grass">
  <include file="go1.xml"/>
  <include file="scene_common.xml"/>
  <!-- a foot or calf on a height field can make several contacts: room beyond MuJoCo 2.2.2's 100 -->
  <size nconmax="400" njmax="2000"/>

  <asset>
    <hfield name="terrain_00_00" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_00_01" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_00_02" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_00_03" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_00_04" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_00_05" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_00_06" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_00_07" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_00_08" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_00_09" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_01_00" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_01_01" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_01_02" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_01_03" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_01_04" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_01_05" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_01_06" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_01_07" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_01_08" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_01_09" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_02_00" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_02_01" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_02_02" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_02_03" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_02_04" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_02_05" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_02_06" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_02_07" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_02_08" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_02_09" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_03_00" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_03_01" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_03_02" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_03_03" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_03_04" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_03_05" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_03_06" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_03_07" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_03_08" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_03_09" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_04_00" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_04_01" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_04_02" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_04_03" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_04_04" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_04_05" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_04_06" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_04_07" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_04_08" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_04_09" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_05_00" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_05_01" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_05_02" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_05_03" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_05_04" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_05_05" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_05_06" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_05_07" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_05_08" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_05_09" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_06_00" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_06_01" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_06_02" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_06_03" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_06_04" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_06_05" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_06_06" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_06_07" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_06_08" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_06_09" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_07_00" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_07_01" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_07_02" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_07_03" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_07_04" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_07_05" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_07_06" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_07_07" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_07_08" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_07_09" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_08_00" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_08_01" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_08_02" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_08_03" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_08_04" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_08_05" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_08_06" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_08_07" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_08_08" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_08_09" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_09_00" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_09_01" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_09_02" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_09_03" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_09_04" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_09_05" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_09_06" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_09_07" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_09_08" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_09_09" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_10_00" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_10_01" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_10_02" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_10_03" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_10_04" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_10_05" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_10_06" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_10_07" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_10_08" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_10_09" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_11_00" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_11_01" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_11_02" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_11_03" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_11_04" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_11_05" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_11_06" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_11_07" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_11_08" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_11_09" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_12_00" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_12_01" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_12_02" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_12_03" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_12_04" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_12_05" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_12_06" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_12_07" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_12_08" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_12_09" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_13_00" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_13_01" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_13_02" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_13_03" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_13_04" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_13_05" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_13_06" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_13_07" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_13_08" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_13_09" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_14_00" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_14_01" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_14_02" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_14_03" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_14_04" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_14_05" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_14_06" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_14_07" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_14_08" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_14_09" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_15_00" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_15_01" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_15_02" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_15_03" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_15_04" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_15_05" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_15_06" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_15_07" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_15_08" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_15_09" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_16_00" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_16_01" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_16_02" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_16_03" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_16_04" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_16_05" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_16_06" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_16_07" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_16_08" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_16_09" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_17_00" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_17_01" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_17_02" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_17_03" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_17_04" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_17_05" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_17_06" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_17_07" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_17_08" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_17_09" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_18_00" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_18_01" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_18_02" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_18_03" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_18_04" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_18_05" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_18_06" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_18_07" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_18_08" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_18_09" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_19_00" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_19_01" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_19_02" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_19_03" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_19_04" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_19_05" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_19_06" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_19_07" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_19_08" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
    <hfield name="terrain_19_09" nrow="5" ncol="5" size="0.5 0.5 0.04 0.5"/>
  </asset>

  <worldbody>
    <geom name="floor" type="plane" pos="0 0 -0.01" size="40 40 0.25" material="floor" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_00_00" type="hfield" hfield="terrain_00_00" pos="-1.5 -4.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_00_01" type="hfield" hfield="terrain_00_01" pos="-1.5 -3.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_00_02" type="hfield" hfield="terrain_00_02" pos="-1.5 -2.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_00_03" type="hfield" hfield="terrain_00_03" pos="-1.5 -1.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_00_04" type="hfield" hfield="terrain_00_04" pos="-1.5 -0.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_00_05" type="hfield" hfield="terrain_00_05" pos="-1.5 0.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_00_06" type="hfield" hfield="terrain_00_06" pos="-1.5 1.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_00_07" type="hfield" hfield="terrain_00_07" pos="-1.5 2.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_00_08" type="hfield" hfield="terrain_00_08" pos="-1.5 3.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_00_09" type="hfield" hfield="terrain_00_09" pos="-1.5 4.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_01_00" type="hfield" hfield="terrain_01_00" pos="-0.5 -4.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_01_01" type="hfield" hfield="terrain_01_01" pos="-0.5 -3.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_01_02" type="hfield" hfield="terrain_01_02" pos="-0.5 -2.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_01_03" type="hfield" hfield="terrain_01_03" pos="-0.5 -1.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_01_04" type="hfield" hfield="terrain_01_04" pos="-0.5 -0.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_01_05" type="hfield" hfield="terrain_01_05" pos="-0.5 0.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_01_06" type="hfield" hfield="terrain_01_06" pos="-0.5 1.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_01_07" type="hfield" hfield="terrain_01_07" pos="-0.5 2.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_01_08" type="hfield" hfield="terrain_01_08" pos="-0.5 3.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_01_09" type="hfield" hfield="terrain_01_09" pos="-0.5 4.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_02_00" type="hfield" hfield="terrain_02_00" pos="0.5 -4.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_02_01" type="hfield" hfield="terrain_02_01" pos="0.5 -3.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_02_02" type="hfield" hfield="terrain_02_02" pos="0.5 -2.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_02_03" type="hfield" hfield="terrain_02_03" pos="0.5 -1.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_02_04" type="hfield" hfield="terrain_02_04" pos="0.5 -0.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_02_05" type="hfield" hfield="terrain_02_05" pos="0.5 0.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_02_06" type="hfield" hfield="terrain_02_06" pos="0.5 1.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_02_07" type="hfield" hfield="terrain_02_07" pos="0.5 2.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_02_08" type="hfield" hfield="terrain_02_08" pos="0.5 3.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_02_09" type="hfield" hfield="terrain_02_09" pos="0.5 4.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_03_00" type="hfield" hfield="terrain_03_00" pos="1.5 -4.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_03_01" type="hfield" hfield="terrain_03_01" pos="1.5 -3.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_03_02" type="hfield" hfield="terrain_03_02" pos="1.5 -2.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_03_03" type="hfield" hfield="terrain_03_03" pos="1.5 -1.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_03_04" type="hfield" hfield="terrain_03_04" pos="1.5 -0.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_03_05" type="hfield" hfield="terrain_03_05" pos="1.5 0.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_03_06" type="hfield" hfield="terrain_03_06" pos="1.5 1.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_03_07" type="hfield" hfield="terrain_03_07" pos="1.5 2.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_03_08" type="hfield" hfield="terrain_03_08" pos="1.5 3.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_03_09" type="hfield" hfield="terrain_03_09" pos="1.5 4.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_04_00" type="hfield" hfield="terrain_04_00" pos="2.5 -4.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_04_01" type="hfield" hfield="terrain_04_01" pos="2.5 -3.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_04_02" type="hfield" hfield="terrain_04_02" pos="2.5 -2.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_04_03" type="hfield" hfield="terrain_04_03" pos="2.5 -1.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_04_04" type="hfield" hfield="terrain_04_04" pos="2.5 -0.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_04_05" type="hfield" hfield="terrain_04_05" pos="2.5 0.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_04_06" type="hfield" hfield="terrain_04_06" pos="2.5 1.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_04_07" type="hfield" hfield="terrain_04_07" pos="2.5 2.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_04_08" type="hfield" hfield="terrain_04_08" pos="2.5 3.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_04_09" type="hfield" hfield="terrain_04_09" pos="2.5 4.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_05_00" type="hfield" hfield="terrain_05_00" pos="3.5 -4.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_05_01" type="hfield" hfield="terrain_05_01" pos="3.5 -3.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_05_02" type="hfield" hfield="terrain_05_02" pos="3.5 -2.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_05_03" type="hfield" hfield="terrain_05_03" pos="3.5 -1.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_05_04" type="hfield" hfield="terrain_05_04" pos="3.5 -0.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_05_05" type="hfield" hfield="terrain_05_05" pos="3.5 0.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_05_06" type="hfield" hfield="terrain_05_06" pos="3.5 1.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_05_07" type="hfield" hfield="terrain_05_07" pos="3.5 2.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_05_08" type="hfield" hfield="terrain_05_08" pos="3.5 3.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_05_09" type="hfield" hfield="terrain_05_09" pos="3.5 4.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_06_00" type="hfield" hfield="terrain_06_00" pos="4.5 -4.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_06_01" type="hfield" hfield="terrain_06_01" pos="4.5 -3.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_06_02" type="hfield" hfield="terrain_06_02" pos="4.5 -2.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_06_03" type="hfield" hfield="terrain_06_03" pos="4.5 -1.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_06_04" type="hfield" hfield="terrain_06_04" pos="4.5 -0.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_06_05" type="hfield" hfield="terrain_06_05" pos="4.5 0.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_06_06" type="hfield" hfield="terrain_06_06" pos="4.5 1.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_06_07" type="hfield" hfield="terrain_06_07" pos="4.5 2.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_06_08" type="hfield" hfield="terrain_06_08" pos="4.5 3.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_06_09" type="hfield" hfield="terrain_06_09" pos="4.5 4.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_07_00" type="hfield" hfield="terrain_07_00" pos="5.5 -4.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_07_01" type="hfield" hfield="terrain_07_01" pos="5.5 -3.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_07_02" type="hfield" hfield="terrain_07_02" pos="5.5 -2.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_07_03" type="hfield" hfield="terrain_07_03" pos="5.5 -1.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_07_04" type="hfield" hfield="terrain_07_04" pos="5.5 -0.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_07_05" type="hfield" hfield="terrain_07_05" pos="5.5 0.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_07_06" type="hfield" hfield="terrain_07_06" pos="5.5 1.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_07_07" type="hfield" hfield="terrain_07_07" pos="5.5 2.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_07_08" type="hfield" hfield="terrain_07_08" pos="5.5 3.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_07_09" type="hfield" hfield="terrain_07_09" pos="5.5 4.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_08_00" type="hfield" hfield="terrain_08_00" pos="6.5 -4.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_08_01" type="hfield" hfield="terrain_08_01" pos="6.5 -3.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_08_02" type="hfield" hfield="terrain_08_02" pos="6.5 -2.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_08_03" type="hfield" hfield="terrain_08_03" pos="6.5 -1.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_08_04" type="hfield" hfield="terrain_08_04" pos="6.5 -0.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_08_05" type="hfield" hfield="terrain_08_05" pos="6.5 0.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_08_06" type="hfield" hfield="terrain_08_06" pos="6.5 1.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_08_07" type="hfield" hfield="terrain_08_07" pos="6.5 2.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_08_08" type="hfield" hfield="terrain_08_08" pos="6.5 3.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_08_09" type="hfield" hfield="terrain_08_09" pos="6.5 4.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_09_00" type="hfield" hfield="terrain_09_00" pos="7.5 -4.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_09_01" type="hfield" hfield="terrain_09_01" pos="7.5 -3.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_09_02" type="hfield" hfield="terrain_09_02" pos="7.5 -2.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_09_03" type="hfield" hfield="terrain_09_03" pos="7.5 -1.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_09_04" type="hfield" hfield="terrain_09_04" pos="7.5 -0.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_09_05" type="hfield" hfield="terrain_09_05" pos="7.5 0.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_09_06" type="hfield" hfield="terrain_09_06" pos="7.5 1.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_09_07" type="hfield" hfield="terrain_09_07" pos="7.5 2.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_09_08" type="hfield" hfield="terrain_09_08" pos="7.5 3.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_09_09" type="hfield" hfield="terrain_09_09" pos="7.5 4.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_10_00" type="hfield" hfield="terrain_10_00" pos="8.5 -4.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_10_01" type="hfield" hfield="terrain_10_01" pos="8.5 -3.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_10_02" type="hfield" hfield="terrain_10_02" pos="8.5 -2.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_10_03" type="hfield" hfield="terrain_10_03" pos="8.5 -1.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_10_04" type="hfield" hfield="terrain_10_04" pos="8.5 -0.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_10_05" type="hfield" hfield="terrain_10_05" pos="8.5 0.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_10_06" type="hfield" hfield="terrain_10_06" pos="8.5 1.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_10_07" type="hfield" hfield="terrain_10_07" pos="8.5 2.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_10_08" type="hfield" hfield="terrain_10_08" pos="8.5 3.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_10_09" type="hfield" hfield="terrain_10_09" pos="8.5 4.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_11_00" type="hfield" hfield="terrain_11_00" pos="9.5 -4.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_11_01" type="hfield" hfield="terrain_11_01" pos="9.5 -3.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_11_02" type="hfield" hfield="terrain_11_02" pos="9.5 -2.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_11_03" type="hfield" hfield="terrain_11_03" pos="9.5 -1.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_11_04" type="hfield" hfield="terrain_11_04" pos="9.5 -0.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_11_05" type="hfield" hfield="terrain_11_05" pos="9.5 0.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_11_06" type="hfield" hfield="terrain_11_06" pos="9.5 1.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_11_07" type="hfield" hfield="terrain_11_07" pos="9.5 2.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_11_08" type="hfield" hfield="terrain_11_08" pos="9.5 3.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_11_09" type="hfield" hfield="terrain_11_09" pos="9.5 4.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_12_00" type="hfield" hfield="terrain_12_00" pos="10.5 -4.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_12_01" type="hfield" hfield="terrain_12_01" pos="10.5 -3.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_12_02" type="hfield" hfield="terrain_12_02" pos="10.5 -2.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_12_03" type="hfield" hfield="terrain_12_03" pos="10.5 -1.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_12_04" type="hfield" hfield="terrain_12_04" pos="10.5 -0.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_12_05" type="hfield" hfield="terrain_12_05" pos="10.5 0.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_12_06" type="hfield" hfield="terrain_12_06" pos="10.5 1.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_12_07" type="hfield" hfield="terrain_12_07" pos="10.5 2.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_12_08" type="hfield" hfield="terrain_12_08" pos="10.5 3.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_12_09" type="hfield" hfield="terrain_12_09" pos="10.5 4.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_13_00" type="hfield" hfield="terrain_13_00" pos="11.5 -4.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_13_01" type="hfield" hfield="terrain_13_01" pos="11.5 -3.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_13_02" type="hfield" hfield="terrain_13_02" pos="11.5 -2.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_13_03" type="hfield" hfield="terrain_13_03" pos="11.5 -1.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_13_04" type="hfield" hfield="terrain_13_04" pos="11.5 -0.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_13_05" type="hfield" hfield="terrain_13_05" pos="11.5 0.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_13_06" type="hfield" hfield="terrain_13_06" pos="11.5 1.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_13_07" type="hfield" hfield="terrain_13_07" pos="11.5 2.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_13_08" type="hfield" hfield="terrain_13_08" pos="11.5 3.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_13_09" type="hfield" hfield="terrain_13_09" pos="11.5 4.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_14_00" type="hfield" hfield="terrain_14_00" pos="12.5 -4.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_14_01" type="hfield" hfield="terrain_14_01" pos="12.5 -3.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_14_02" type="hfield" hfield="terrain_14_02" pos="12.5 -2.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_14_03" type="hfield" hfield="terrain_14_03" pos="12.5 -1.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_14_04" type="hfield" hfield="terrain_14_04" pos="12.5 -0.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_14_05" type="hfield" hfield="terrain_14_05" pos="12.5 0.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_14_06" type="hfield" hfield="terrain_14_06" pos="12.5 1.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_14_07" type="hfield" hfield="terrain_14_07" pos="12.5 2.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_14_08" type="hfield" hfield="terrain_14_08" pos="12.5 3.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_14_09" type="hfield" hfield="terrain_14_09" pos="12.5 4.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_15_00" type="hfield" hfield="terrain_15_00" pos="13.5 -4.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_15_01" type="hfield" hfield="terrain_15_01" pos="13.5 -3.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_15_02" type="hfield" hfield="terrain_15_02" pos="13.5 -2.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_15_03" type="hfield" hfield="terrain_15_03" pos="13.5 -1.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_15_04" type="hfield" hfield="terrain_15_04" pos="13.5 -0.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_15_05" type="hfield" hfield="terrain_15_05" pos="13.5 0.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_15_06" type="hfield" hfield="terrain_15_06" pos="13.5 1.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_15_07" type="hfield" hfield="terrain_15_07" pos="13.5 2.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_15_08" type="hfield" hfield="terrain_15_08" pos="13.5 3.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_15_09" type="hfield" hfield="terrain_15_09" pos="13.5 4.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_16_00" type="hfield" hfield="terrain_16_00" pos="14.5 -4.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_16_01" type="hfield" hfield="terrain_16_01" pos="14.5 -3.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_16_02" type="hfield" hfield="terrain_16_02" pos="14.5 -2.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_16_03" type="hfield" hfield="terrain_16_03" pos="14.5 -1.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_16_04" type="hfield" hfield="terrain_16_04" pos="14.5 -0.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_16_05" type="hfield" hfield="terrain_16_05" pos="14.5 0.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_16_06" type="hfield" hfield="terrain_16_06" pos="14.5 1.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_16_07" type="hfield" hfield="terrain_16_07" pos="14.5 2.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_16_08" type="hfield" hfield="terrain_16_08" pos="14.5 3.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_16_09" type="hfield" hfield="terrain_16_09" pos="14.5 4.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_17_00" type="hfield" hfield="terrain_17_00" pos="15.5 -4.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_17_01" type="hfield" hfield="terrain_17_01" pos="15.5 -3.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_17_02" type="hfield" hfield="terrain_17_02" pos="15.5 -2.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_17_03" type="hfield" hfield="terrain_17_03" pos="15.5 -1.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_17_04" type="hfield" hfield="terrain_17_04" pos="15.5 -0.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_17_05" type="hfield" hfield="terrain_17_05" pos="15.5 0.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_17_06" type="hfield" hfield="terrain_17_06" pos="15.5 1.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_17_07" type="hfield" hfield="terrain_17_07" pos="15.5 2.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_17_08" type="hfield" hfield="terrain_17_08" pos="15.5 3.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_17_09" type="hfield" hfield="terrain_17_09" pos="15.5 4.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_18_00" type="hfield" hfield="terrain_18_00" pos="16.5 -4.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_18_01" type="hfield" hfield="terrain_18_01" pos="16.5 -3.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_18_02" type="hfield" hfield="terrain_18_02" pos="16.5 -2.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_18_03" type="hfield" hfield="terrain_18_03" pos="16.5 -1.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_18_04" type="hfield" hfield="terrain_18_04" pos="16.5 -0.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_18_05" type="hfield" hfield="terrain_18_05" pos="16.5 0.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_18_06" type="hfield" hfield="terrain_18_06" pos="16.5 1.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_18_07" type="hfield" hfield="terrain_18_07" pos="16.5 2.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_18_08" type="hfield" hfield="terrain_18_08" pos="16.5 3.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_18_09" type="hfield" hfield="terrain_18_09" pos="16.5 4.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_19_00" type="hfield" hfield="terrain_19_00" pos="17.5 -4.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_19_01" type="hfield" hfield="terrain_19_01" pos="17.5 -3.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_19_02" type="hfield" hfield="terrain_19_02" pos="17.5 -2.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_19_03" type="hfield" hfield="terrain_19_03" pos="17.5 -1.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_19_04" type="hfield" hfield="terrain_19_04" pos="17.5 -0.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_19_05" type="hfield" hfield="terrain_19_05" pos="17.5 0.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_19_06" type="hfield" hfield="terrain_19_06" pos="17.5 1.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_19_07" type="hfield" hfield="terrain_19_07" pos="17.5 2.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_19_08" type="hfield" hfield="terrain_19_08" pos="17.5 3.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
    <geom name="terrain_patch_19_09" type="hfield" hfield="terrain_19_09" pos="17.5 4.5 0" material="grass" priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"/>
  </worldbody>
</mujoco>
