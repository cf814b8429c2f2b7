#!/usr/bin/env python3
"""Writes assets/go1/scene_grass.xml: the grass area as a grid of 1 m height-field tiles.

Resolution: a foot on a height field touches every prism under it and MuJoCo 2.2.2 makes a contact for
each, so the sample spacing sets the contact count and the step's cost: at 5 cm, 48 contacts on average
under random targets (7 on flat ground) and 2.0x real time; at 10 cm, 4.1x (flat: 25.7x, same load). One
core, quiet, `robot_bench --scenario grass` (issue 18, 2026-12-23): 10 cm 68.5 control steps/s (up to 32
contacts in a physics step), 20 cm 80.1 (28), 25 cm 112.7 (18), so the tiles are sampled every 25 cm.

MuJoCo gives each geom one friction, so friction that varies across patches needs one geom per patch; each
tile has its own height field so the bumps do not repeat. The tiles declare only their size and resolution:
MujocoGo1 fills the heights and the patch frictions from sim.terrain_seed when it loads the scene
(src/aprl/robot/terrain.cc), so the ground is regenerated from the seed. Run from the repository root.
"""

X_RANGE = (-2, 18)   # m; the evaluation path runs along +x from the origin
Y_RANGE = (-5, 5)    # m
TILE = 1.0           # m, one friction patch
POINTS = 5           # height samples per tile side (25 cm apart); tile borders share their samples
MAX_HEIGHT = 0.04    # m, the highest bump (the field spans 0 to this)
BASE = 0.5           # m of solid ground under a tile, so the reset's height search starts inside it
# Contact like the feet's own (go1.xml), so only friction and shape differ from flat ground; priority 2
# makes foot contacts take the patch's friction.
CONTACT = 'priority="2" condim="6" friction="0.8 0.02 0.01" solimp="0.015 1 0.031"'


def main():
    half = TILE / 2
    tiles = [(i, j) for i in range(int((X_RANGE[1] - X_RANGE[0]) / TILE))
             for j in range(int((Y_RANGE[1] - Y_RANGE[0]) / TILE))]
    assets, geoms = [], []
    for i, j in tiles:
        name = f"{i:02d}_{j:02d}"
        x = X_RANGE[0] + (i + 0.5) * TILE
        y = Y_RANGE[0] + (j + 0.5) * TILE
        assets.append(f'    <hfield name="terrain_{name}" nrow="{POINTS}" ncol="{POINTS}" '
                      f'size="{half} {half} {MAX_HEIGHT} {BASE}"/>')
        geoms.append(f'    <geom name="terrain_patch_{name}" type="hfield" hfield="terrain_{name}" '
                     f'pos="{x:g} {y:g} 0" material="grass" {CONTACT}/>')
    text = f"""<!--
  Grass (scenario "grass"): uneven ground of up to {MAX_HEIGHT * 100:g} cm with friction that varies from patch to patch,
  over x in [{X_RANGE[0]}, {X_RANGE[1]}] m and y in [{Y_RANGE[0]}, {Y_RANGE[1]}] m ({len(tiles)} tiles of {TILE:g} m). Written by
  tools/make_grass_scene.py; the heights and frictions come from sim.terrain_seed at load time. Outside
  the area, 1 cm lower, is flat ground (the bumps fade to zero at the area's edge).
-->
<mujoco model="go1_grass">
  <include file="go1.xml"/>
  <include file="scene_common.xml"/>
  <!-- a foot or calf on a height field can make several contacts: room beyond MuJoCo 2.2.2's 100 -->
  <size nconmax="400" njmax="2000"/>

  <asset>
{chr(10).join(assets)}
  </asset>

  <worldbody>
    <geom name="floor" type="plane" pos="0 0 -0.01" size="40 40 0.25" material="floor" {CONTACT}/>
{chr(10).join(geoms)}
  </worldbody>
</mujoco>
"""
    with open("assets/go1/scene_grass.xml", "w") as f:
        f.write(text)


if __name__ == "__main__":
    main()
