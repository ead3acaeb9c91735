<!--
  virtualrig base scene: the hand-written part of every hull model.

  The builder (virtualrig.build) loads this file into an MjSpec and adds the segmented hull, its buoyancy
  springs and dampers procedurally.  Order follows MuJoCo Menagerie: compiler, option, visual, assets,
  defaults, worldbody.  The water plane is at z = 0, which is also the hull girder's neutral axis at rest.
-->
<mujoco model="virtualrig_base">
  <!-- Radians everywhere: MuJoCo 4 reads angles as degrees unless told otherwise.  fusestatic: a body welded to
       its parent (a weight carrying added mass in air, an exciter's frame) is merged into it when the model is
       compiled, inertia combined, sites and geoms kept: fewer bodies for MuJoCo's kinematics, same dynamics. -->
  <compiler angle="radian" autolimits="true" fusestatic="true"/>
  <!-- RK4 keeps 99.99 % of an undamped hull's energy over 10 s (TOOLCHAIN.md); the discrete integrator is
       dissipative and would bias every identified damping value.  The builder sets the time step. -->
  <option integrator="RK4" gravity="0 0 -9.80665" timestep="0.001">
    <flag contact="disable"/>
  </option>

  <visual>
    <headlight ambient="0.4 0.4 0.4" diffuse="0.6 0.6 0.6"/>
    <rgba haze="0.15 0.25 0.35 1"/>
    <global azimuth="120" elevation="-20"/>
  </visual>

  <asset>
    <texture name="grid" type="2d" builtin="checker" rgb1="0.2 0.3 0.4" rgb2="0.1 0.2 0.3" width="512"
             height="512" mark="edge" markrgb="0.3 0.4 0.5"/>
    <material name="floor" texture="grid" texrepeat="8 8" reflectance="0.05"/>
    <material name="water" rgba="0.2 0.45 0.75 0.25"/>
    <material name="hull" rgba="0.55 0.25 0.2 1"/>
    <material name="weight" rgba="0.35 0.35 0.38 1"/>
  </asset>

  <default>
    <!-- Visual-only geometry: no collision, no mass (segment inertia is given explicitly). -->
    <default class="visual">
      <geom type="box" contype="0" conaffinity="0" group="1" density="0" material="hull"/>
    </default>
    <default class="bend">
      <joint type="hinge" axis="0 1 0"/>
    </default>
    <default class="shear">
      <joint type="slide" axis="0 0 1"/>
    </default>
    <default class="instrument">
      <site type="sphere" size="0.01" rgba="1 0.8 0 1" group="2"/>
    </default>
    <default class="spring_site">
      <site type="sphere" size="0.01" rgba="0.2 0.8 0.3 1" group="3"/>
    </default>
  </default>

  <worldbody>
    <light name="sun" pos="0 0 50" dir="0 0 -1" directional="true"/>
    <!-- The water surface: visual only.  Its size is set by the builder to the hull's length. -->
    <geom name="water_surface" type="plane" size="1 1 0.01" material="water" contype="0" conaffinity="0"
          group="0"/>
    <geom name="floor" type="plane" size="1 1 0.01" material="floor" contype="0" conaffinity="0" group="0"/>
  </worldbody>
</mujoco>
