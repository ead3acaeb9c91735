<!-- The scene of cort-lines.xml, in MuJoCo Menagerie's layout: python -m mujoco.viewer --mjcf=THIS_FILE,
     then Load key 'rest' for the rest state.  The water plane is at z = 0, the girder's neutral axis. -->
<mujoco model="virtualrig_cort-lines scene">
  <include file="cort-lines.xml"/>

  <visual>
    <headlight ambient="0.4 0.4 0.4" diffuse="0.6 0.6 0.6"/>
    <rgba haze="0.15 0.25 0.35 1"/>
    <global azimuth="90" elevation="-10"/>
  </visual>

  <asset>
    <texture name="scene_grid" type="2d" builtin="checker" rgb1="0.2 0.3 0.4" rgb2="0.1 0.2 0.3" width="512"
             height="512" mark="edge" markrgb="0.3 0.4 0.5"/>
    <material name="scene_floor" texture="scene_grid" texrepeat="8 8" reflectance="0.05"/>
    <material name="scene_water" rgba="0.2 0.45 0.75 0.25"/>
  </asset>

  <worldbody>
    <light name="scene_sun" pos="150.64739999999998 0 301.29479999999995" dir="0 0 -1" directional="true"/>
    <geom name="scene_water_surface" type="plane" size="225.97109999999998 225.97109999999998 2.259711" pos="150.64739999999998 0 0"
          material="scene_water" contype="0" conaffinity="0"/>
    <geom name="scene_floor" type="plane" size="225.97109999999998 225.97109999999998 2.259711" pos="150.64739999999998 0 -29.870399999999997"
          material="scene_floor" contype="0" conaffinity="0"/>
    <camera name="side" pos="150.64739999999998 -331.42427999999995 30.129479999999997" xyaxes="1 0 0 0 0.09 1"/>
  </worldbody>
</mujoco>
