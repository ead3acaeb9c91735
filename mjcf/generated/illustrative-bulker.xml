<mujoco model="virtualrig_illustrative-bulker">
  <!-- virtualrig illustrative-bulker: 20 segments, written from the MjSpec at 6 significant digits; load key 'rest'
       for the rest state of this file. -->
  <!-- Radians everywhere: MuJoCo 4 reads angles as degrees unless told otherwise.  fusestatic: a body welded to
       its parent (a weight carrying added mass in air, an exciter's frame) is merged into it when the model is
       compiled, inertia combined, sites and geoms kept: fewer bodies for MuJoCo's kinematics, same dynamics. -->
  <compiler angle="radian"/>

  <option timestep="0.004" gravity="0 0 -9.80665" integrator="RK4">
    <flag contact="disable"/>
  </option>

  <statistic extent="200" center="100 0 0"/>

  <visual>
    <global azimuth="120" elevation="-20"/>
    <headlight ambient="0.4 0.4 0.4" diffuse="0.6 0.6 0.6"/>
    <rgba haze="0.15 0.25 0.35 1"/>
  </visual>

  <default>
    <default class="visual">
      <geom type="box" contype="0" conaffinity="0" group="1" density="0" material="hull"/>
    </default>
    <default class="bend">
      <joint axis="0 1 0"/>
    </default>
    <default class="shear">
      <joint type="slide"/>
    </default>
    <default class="instrument">
      <site size="0.5 0 0" group="2" rgba="1 0.8 0 1"/>
    </default>
    <default class="spring_site">
      <site size="0.5 0 0" group="3" rgba="0.2 0.8 0.3 1"/>
    </default>
  </default>

  <asset>
    <material name="hull" rgba="0.55 0.25 0.2 1"/>
    <material name="weight" rgba="0.35 0.35 0.38 1"/>
  </asset>

  <worldbody>
    <site name="ground_reference" class="spring_site"/>
    <body name="segment_10" pos="105 0 0">
      <inertial pos="0 0 0" mass="3700000" diaginertia="5.85833e+07 3.08333e+07 3.08333e+07"/>
      <joint name="root_heave" type="slide"/>
      <joint name="root_pitch" pos="-5 0 0" axis="0 1 0"/>
      <geom name="segment_10_visual" class="visual" size="4.9 16 9" pos="0 0 -2"/>
      <site name="segment_10_centre" class="instrument"/>
      <site name="joint_9" class="instrument" pos="-5 0 0"/>
      <site name="buoyancy+hydrodynamic_viscous_10_aft_site" class="spring_site" pos="-2.88675 0 0"/>
      <site name="buoyancy+hydrodynamic_viscous_10_fwd_site" class="spring_site" pos="2.88675 0 0"/>
      <body name="segment_11" pos="10 0 0">
        <inertial pos="0 0 0" mass="3700000" diaginertia="5.85833e+07 3.08333e+07 3.08333e+07"/>
        <joint name="shear_10" class="shear" stiffness="1.6e+10" pos="-5 0 0"/>
        <joint name="bend_10" class="bend" stiffness="1.863e+12" damping="7.452e+09" pos="-5 0 0"/>
        <geom name="segment_11_visual" class="visual" size="4.9 16 9" pos="0 0 -2"/>
        <site name="segment_11_centre" class="instrument"/>
        <site name="joint_10" class="instrument" pos="-5 0 0"/>
        <site name="buoyancy+hydrodynamic_viscous_11_aft_site" class="spring_site" pos="-2.88675 0 0"/>
        <site name="buoyancy+hydrodynamic_viscous_11_fwd_site" class="spring_site" pos="2.88675 0 0"/>
        <body name="segment_12" pos="10 0 0">
          <inertial pos="-0.0113379 0 0" mass="3675000" diaginertia="5.81866e+07 3.06245e+07 3.06245e+07"/>
          <joint name="shear_11" class="shear" stiffness="1.6e+10" pos="-5 0 0"/>
          <joint name="bend_11" class="bend" stiffness="1.85649e+12" damping="7.42597e+09" pos="-5 0 0"/>
          <geom name="segment_12_visual" class="visual" size="4.9 16 9" pos="0 0 -2"/>
          <site name="segment_12_centre" class="instrument"/>
          <site name="joint_11" class="instrument" pos="-5 0 0"/>
          <site name="buoyancy+hydrodynamic_viscous_12_aft_site" class="spring_site" pos="-2.88675 0 0"/>
          <site name="buoyancy+hydrodynamic_viscous_12_fwd_site" class="spring_site" pos="2.88675 0 0"/>
          <body name="segment_13" pos="10 0 0">
            <inertial pos="-0.0114943 0 0" mass="3625000" diaginertia="5.73949e+07 3.02079e+07 3.02079e+07"/>
            <joint name="shear_12" class="shear" stiffness="1.6e+10" pos="-5 0 0"/>
            <joint name="bend_12" class="bend" stiffness="1.81113e+12" damping="7.24451e+09" pos="-5 0 0"/>
            <geom name="segment_13_visual" class="visual" size="4.9 16 9" pos="0 0 -2"/>
            <site name="segment_13_centre" class="instrument"/>
            <site name="joint_12" class="instrument" pos="-5 0 0"/>
            <site name="buoyancy+hydrodynamic_viscous_13_aft_site" class="spring_site" pos="-2.88675 0 0"/>
            <site name="buoyancy+hydrodynamic_viscous_13_fwd_site" class="spring_site" pos="2.88675 0 0"/>
            <body name="segment_14" pos="10 0 0">
              <inertial pos="-0.059952 0 0" mass="3475000" diaginertia="5.49971e+07 2.89458e+07 2.89458e+07"/>
              <joint name="shear_13" class="shear" stiffness="1.58733e+10" pos="-5 0 0"/>
              <joint name="bend_13" class="bend" stiffness="1.73921e+12" damping="6.95682e+09" pos="-5 0 0"/>
              <geom name="segment_14_visual" class="visual" size="4.9 16 9" pos="0 0 -2"/>
              <site name="segment_14_centre" class="instrument"/>
              <site name="joint_13" class="instrument" pos="-5 0 0"/>
              <site name="buoyancy_14_aft_site" class="spring_site" pos="-2.91309 0 0"/>
              <site name="hydrodynamic_viscous_14_aft_site" class="spring_site" pos="-2.88675 0 0"/>
              <site name="buoyancy_14_fwd_site" class="spring_site" pos="2.86018 0 0"/>
              <site name="hydrodynamic_viscous_14_fwd_site" class="spring_site" pos="2.88675 0 0"/>
              <body name="segment_15" pos="10 0 0">
                <inertial pos="-0.0645995 0 0" mass="3225000" diaginertia="5.10369e+07 2.68615e+07 2.68615e+07"/>
                <joint name="shear_14" class="shear" stiffness="1.49944e+10" pos="-5 0 0"/>
                <joint name="bend_14" class="bend" stiffness="1.5502e+12" damping="6.20079e+09" pos="-5 0 0"/>
                <geom name="segment_15_visual" class="visual" size="4.9 16 9" pos="0 0 -2"/>
                <site name="segment_15_centre" class="instrument"/>
                <site name="joint_14" class="instrument" pos="-5 0 0"/>
                <site name="buoyancy_15_aft_site" class="spring_site" pos="-2.91394 0 0"/>
                <site name="hydrodynamic_viscous_15_aft_site" class="spring_site" pos="-2.88675 0 0"/>
                <site name="buoyancy_15_fwd_site" class="spring_site" pos="2.8593 0 0"/>
                <site name="hydrodynamic_viscous_15_fwd_site" class="spring_site" pos="2.88675 0 0"/>
                <body name="segment_16" pos="10 0 0">
                  <inertial pos="-0.212121 0 0" mass="2750000" diaginertia="4.33066e+07 2.27929e+07 2.27929e+07"/>
                  <joint name="shear_15" class="shear" stiffness="1.38609e+10" pos="-5 0 0"/>
                  <joint name="bend_15" class="bend" stiffness="1.33561e+12" damping="5.34246e+09" pos="-5 0 0"/>
                  <geom name="segment_16_visual" class="visual" size="4.9 16 9" pos="0 0 -2"/>
                  <site name="segment_16_centre" class="instrument"/>
                  <site name="joint_15" class="instrument" pos="-5 0 0"/>
                  <site name="buoyancy_16_aft_site" class="spring_site" pos="-3.00334 0 0"/>
                  <site name="hydrodynamic_viscous_16_aft_site" class="spring_site" pos="-3.03429 0 0"/>
                  <site name="buoyancy_16_fwd_site" class="spring_site" pos="2.76525 0 0"/>
                  <site name="hydrodynamic_viscous_16_fwd_site" class="spring_site" pos="2.73126 0 0"/>
                  <body name="segment_17" pos="10 0 0">
                    <inertial pos="-0.284553 0 0" mass="2050000" diaginertia="3.2143e+07 1.69173e+07 1.69173e+07"/>
                    <joint name="shear_16" class="shear" stiffness="1.19722e+10" pos="-5 0 0"/>
                    <joint name="bend_16" class="bend" stiffness="1.0816e+12" damping="4.32639e+09" pos="-5 0 0"/>
                    <geom name="segment_17_visual" class="visual" size="4.9 16 9" pos="0 0 -2"/>
                    <site name="segment_17_centre" class="instrument"/>
                    <site name="joint_16" class="instrument" pos="-5 0 0"/>
                    <site name="buoyancy_17_aft_site" class="spring_site" pos="-3.0223 0 0"/>
                    <site name="hydrodynamic_viscous_17_aft_site" class="spring_site" pos="-3.06599 0 0"/>
                    <site name="buoyancy_17_fwd_site" class="spring_site" pos="2.74452 0 0"/>
                    <site name="hydrodynamic_viscous_17_fwd_site" class="spring_site" pos="2.69562 0 0"/>
                    <body name="segment_18" pos="10 0 0">
                      <inertial pos="-0.393939 0 0" mass="1375000" diaginertia="2.13654e+07 1.12449e+07 1.12449e+07"/>
                      <joint name="shear_17" class="shear" stiffness="9.96658e+09" pos="-5 0 0"/>
                      <joint name="bend_17" class="bend" stiffness="8.29071e+11" damping="3.31628e+09" pos="-5 0 0"/>
                      <geom name="segment_18_visual" class="visual" size="4.9 16 9" pos="0 0 -2"/>
                      <site name="segment_18_centre" class="instrument"/>
                      <site name="joint_17" class="instrument" pos="-5 0 0"/>
                      <site name="buoyancy_18_aft_site" class="spring_site" pos="-3.28333 0 0"/>
                      <site name="hydrodynamic_viscous_18_aft_site" class="spring_site" pos="-3.38834 0 0"/>
                      <site name="buoyancy_18_fwd_site" class="spring_site" pos="2.42619 0 0"/>
                      <site name="hydrodynamic_viscous_18_fwd_site" class="spring_site" pos="2.27723 0 0"/>
                      <body name="segment_19" pos="10 0 0">
                        <inertial pos="-0.747126 0 0" mass="725000" diaginertia="1.07102e+07 5.63697e+06 5.63697e+06"/>
                        <joint name="shear_18" class="shear" stiffness="7.95816e+09" pos="-5 0 0"/>
                        <joint name="bend_18" class="bend" stiffness="6.15207e+11" damping="2.46083e+09" pos="-5 0 0"/>
                        <geom name="segment_19_visual" class="visual" size="4.9 16 9" pos="0 0 -2"/>
                        <site name="segment_19_centre" class="instrument"/>
                        <site name="joint_18" class="instrument" pos="-5 0 0"/>
                        <site name="buoyancy_19_aft_site" class="spring_site" pos="-3.63095 0 0"/>
                        <site name="hydrodynamic_viscous_19_aft_site" class="spring_site" pos="-4.02369 0 0"/>
                        <site name="buoyancy_19_fwd_site" class="spring_site" pos="1.86624 0 0"/>
                        <site name="hydrodynamic_viscous_19_fwd_site" class="spring_site" pos="0.690356 0 0"/>
                      </body>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
      <body name="segment_9" pos="-10 0 0">
        <inertial pos="0 0 0" mass="3700000" diaginertia="5.85833e+07 3.08333e+07 3.08333e+07"/>
        <joint name="shear_9" class="shear" stiffness="1.6e+10" pos="5 0 0" axis="0 0 -1"/>
        <joint name="bend_9" class="bend" stiffness="1.863e+12" damping="7.452e+09" pos="5 0 0" axis="0 -1 0"/>
        <geom name="segment_9_visual" class="visual" size="4.9 16 9" pos="0 0 -2"/>
        <site name="segment_9_centre" class="instrument"/>
        <site name="joint_8" class="instrument" pos="-5 0 0"/>
        <site name="buoyancy+hydrodynamic_viscous_9_aft_site" class="spring_site" pos="-2.88675 0 0"/>
        <site name="buoyancy+hydrodynamic_viscous_9_fwd_site" class="spring_site" pos="2.88675 0 0"/>
        <body name="segment_8" pos="-10 0 0">
          <inertial pos="0 0 0" mass="3700000" diaginertia="5.85833e+07 3.08333e+07 3.08333e+07"/>
          <joint name="shear_8" class="shear" stiffness="1.6e+10" pos="5 0 0" axis="0 0 -1"/>
          <joint name="bend_8" class="bend" stiffness="1.863e+12" damping="7.452e+09" pos="5 0 0" axis="0 -1 0"/>
          <geom name="segment_8_visual" class="visual" size="4.9 16 9" pos="0 0 -2"/>
          <site name="segment_8_centre" class="instrument"/>
          <site name="joint_7" class="instrument" pos="-5 0 0"/>
          <site name="buoyancy+hydrodynamic_viscous_8_aft_site" class="spring_site" pos="-2.88675 0 0"/>
          <site name="buoyancy+hydrodynamic_viscous_8_fwd_site" class="spring_site" pos="2.88675 0 0"/>
          <body name="segment_7" pos="-10 0 0">
            <inertial pos="0.0113379 0 0" mass="3675000" diaginertia="5.81866e+07 3.06245e+07 3.06245e+07"/>
            <joint name="shear_7" class="shear" stiffness="1.6e+10" pos="5 0 0" axis="0 0 -1"/>
            <joint name="bend_7" class="bend" stiffness="1.85649e+12" damping="7.42597e+09" pos="5 0 0" axis="0 -1 0"/>
            <geom name="segment_7_visual" class="visual" size="4.9 16 9" pos="0 0 -2"/>
            <site name="segment_7_centre" class="instrument"/>
            <site name="joint_6" class="instrument" pos="-5 0 0"/>
            <site name="buoyancy+hydrodynamic_viscous_7_aft_site" class="spring_site" pos="-2.88675 0 0"/>
            <site name="buoyancy+hydrodynamic_viscous_7_fwd_site" class="spring_site" pos="2.88675 0 0"/>
            <body name="segment_6" pos="-10 0 0">
              <inertial pos="0.0114943 0 0" mass="3625000" diaginertia="5.73949e+07 3.02079e+07 3.02079e+07"/>
              <joint name="shear_6" class="shear" stiffness="1.6e+10" pos="5 0 0" axis="0 0 -1"/>
              <joint name="bend_6" class="bend" stiffness="1.81113e+12" damping="7.24451e+09" pos="5 0 0" axis="0 -1 0"/>
              <geom name="segment_6_visual" class="visual" size="4.9 16 9" pos="0 0 -2"/>
              <site name="segment_6_centre" class="instrument"/>
              <site name="joint_5" class="instrument" pos="-5 0 0"/>
              <site name="buoyancy+hydrodynamic_viscous_6_aft_site" class="spring_site" pos="-2.88675 0 0"/>
              <site name="buoyancy+hydrodynamic_viscous_6_fwd_site" class="spring_site" pos="2.88675 0 0"/>
              <body name="segment_5" pos="-10 0 0">
                <inertial pos="0.011655 0 0" mass="3575000" diaginertia="5.66032e+07 2.97912e+07 2.97912e+07"/>
                <joint name="shear_5" class="shear" stiffness="1.59371e+10" pos="5 0 0" axis="0 0 -1"/>
                <joint name="bend_5" class="bend" stiffness="1.74601e+12" damping="6.98405e+09" pos="5 0 0" axis="0 -1 0"/>
                <geom name="segment_5_visual" class="visual" size="4.9 16 9" pos="0 0 -2"/>
                <site name="segment_5_centre" class="instrument"/>
                <site name="joint_4" class="instrument" pos="-5 0 0"/>
                <site name="buoyancy_5_aft_site" class="spring_site" pos="-2.8736 0 0"/>
                <site name="hydrodynamic_viscous_5_aft_site" class="spring_site" pos="-2.88675 0 0"/>
                <site name="buoyancy_5_fwd_site" class="spring_site" pos="2.89984 0 0"/>
                <site name="hydrodynamic_viscous_5_fwd_site" class="spring_site" pos="2.88675 0 0"/>
                <body name="segment_4" pos="-10 0 0">
                  <inertial pos="0.0118203 0 0" mass="3525000" diaginertia="5.58116e+07 2.93745e+07 2.93745e+07"/>
                  <joint name="shear_4" class="shear" stiffness="1.54987e+10" pos="5 0 0" axis="0 0 -1"/>
                  <joint name="bend_4" class="bend" stiffness="1.603e+12" damping="6.41199e+09" pos="5 0 0" axis="0 -1 0"/>
                  <geom name="segment_4_visual" class="visual" size="4.9 16 9" pos="0 0 -2"/>
                  <site name="segment_4_centre" class="instrument"/>
                  <site name="joint_3" class="instrument" pos="-5 0 0"/>
                  <site name="buoyancy_4_aft_site" class="spring_site" pos="-2.87339 0 0"/>
                  <site name="hydrodynamic_viscous_4_aft_site" class="spring_site" pos="-2.88675 0 0"/>
                  <site name="buoyancy_4_fwd_site" class="spring_site" pos="2.90005 0 0"/>
                  <site name="hydrodynamic_viscous_4_fwd_site" class="spring_site" pos="2.88675 0 0"/>
                  <body name="segment_3" pos="-10 0 0">
                    <inertial pos="0.15625 0 0" mass="3200000" diaginertia="5.05182e+07 2.65885e+07 2.65885e+07"/>
                    <joint name="shear_3" class="shear" stiffness="1.4869e+10" pos="5 0 0" axis="0 0 -1"/>
                    <joint name="bend_3" class="bend" stiffness="1.4335e+12" damping="5.734e+09" pos="5 0 0" axis="0 -1 0"/>
                    <geom name="segment_3_visual" class="visual" size="4.9 16 9" pos="0 0 -2"/>
                    <site name="segment_3_centre" class="instrument"/>
                    <site name="joint_2" class="instrument" pos="-5 0 0"/>
                    <site name="buoyancy_3_aft_site" class="spring_site" pos="-2.81587 0 0"/>
                    <site name="hydrodynamic_viscous_3_aft_site" class="spring_site" pos="-2.73126 0 0"/>
                    <site name="buoyancy_3_fwd_site" class="spring_site" pos="2.95593 0 0"/>
                    <site name="hydrodynamic_viscous_3_fwd_site" class="spring_site" pos="3.03429 0 0"/>
                    <body name="segment_2" pos="-10 0 0">
                      <inertial pos="0.192308 0 0" mass="2600000" diaginertia="4.0984e+07 2.15705e+07 2.15705e+07"/>
                      <joint name="shear_2" class="shear" stiffness="1.34861e+10" pos="5 0 0" axis="0 0 -1"/>
                      <joint name="bend_2" class="bend" stiffness="1.18555e+12" damping="4.74219e+09" pos="5 0 0" axis="0 -1 0"/>
                      <geom name="segment_2_visual" class="visual" size="4.9 16 9" pos="0 0 -2"/>
                      <site name="segment_2_centre" class="instrument"/>
                      <site name="joint_1" class="instrument" pos="-5 0 0"/>
                      <site name="buoyancy_2_aft_site" class="spring_site" pos="-2.80929 0 0"/>
                      <site name="hydrodynamic_viscous_2_aft_site" class="spring_site" pos="-2.69562 0 0"/>
                      <site name="buoyancy_2_fwd_site" class="spring_site" pos="2.96219 0 0"/>
                      <site name="hydrodynamic_viscous_2_fwd_site" class="spring_site" pos="3.06599 0 0"/>
                      <body name="segment_1" pos="-10 0 0">
                        <inertial pos="0.377778 0 0" mass="1875000" diaginertia="2.91791e+07 1.53574e+07 1.53574e+07"/>
                        <joint name="shear_1" class="shear" stiffness="1.19158e+10" pos="5 0 0" axis="0 0 -1"/>
                        <joint name="bend_1" class="bend" stiffness="9.33166e+11" damping="3.73266e+09" pos="5 0 0" axis="0 -1 0"/>
                        <geom name="segment_1_visual" class="visual" size="4.9 16 9" pos="0 0 -2"/>
                        <site name="segment_1_centre" class="instrument"/>
                        <site name="joint_0" class="instrument" pos="-5 0 0"/>
                        <site name="buoyancy_1_aft_site" class="spring_site" pos="-2.61583 0 0"/>
                        <site name="hydrodynamic_viscous_1_aft_site" class="spring_site" pos="-2.27723 0 0"/>
                        <site name="buoyancy_1_fwd_site" class="spring_site" pos="3.13434 0 0"/>
                        <site name="hydrodynamic_viscous_1_fwd_site" class="spring_site" pos="3.38834 0 0"/>
                        <body name="segment_0" pos="-10 0 0">
                          <inertial pos="0.691057 0 0" mass="1025000" diaginertia="1.52991e+07 8.05217e+06 8.05217e+06"/>
                          <joint name="shear_0" class="shear" stiffness="9.96658e+09" pos="5 0 0" axis="0 0 -1"/>
                          <joint name="bend_0" class="bend" stiffness="7.19544e+11" damping="2.87818e+09" pos="5 0 0" axis="0 -1 0"/>
                          <geom name="segment_0_visual" class="visual" size="4.9 16 9" pos="0 0 -2"/>
                          <site name="segment_0_centre" class="instrument"/>
                          <site name="buoyancy_0_aft_site" class="spring_site" pos="-2.48577 0 0"/>
                          <site name="hydrodynamic_viscous_0_aft_site" class="spring_site" pos="-0.690356 0 0"/>
                          <site name="buoyancy_0_fwd_site" class="spring_site" pos="3.23846 0 0"/>
                          <site name="hydrodynamic_viscous_0_fwd_site" class="spring_site" pos="4.02369 0 0"/>
                        </body>
                      </body>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <actuator>
    <general name="buoyancy_0_aft" site="buoyancy_0_aft_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="4.47327e+06 -779016"/>
    <general name="hydrodynamic_viscous_0_aft" site="hydrodynamic_viscous_0_aft_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="0 0 -25000"/>
    <general name="buoyancy_0_fwd" site="buoyancy_0_fwd_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="5.57855e+06 -779016"/>
    <general name="hydrodynamic_viscous_0_fwd" site="hydrodynamic_viscous_0_fwd_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="0 0 -25000"/>
    <general name="buoyancy_1_aft" site="buoyancy_1_aft_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="8.81474e+06 -1.13083e+06"/>
    <general name="hydrodynamic_viscous_1_aft" site="hydrodynamic_viscous_1_aft_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="0 0 -75000"/>
    <general name="buoyancy_1_fwd" site="buoyancy_1_fwd_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="9.57272e+06 -1.13083e+06"/>
    <general name="hydrodynamic_viscous_1_fwd" site="hydrodynamic_viscous_1_fwd_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="0 0 -75000"/>
    <general name="buoyancy_2_aft" site="buoyancy_2_aft_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="1.22368e+07 -1.36956e+06"/>
    <general name="hydrodynamic_viscous_2_aft" site="hydrodynamic_viscous_2_aft_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="0 0 -112500"/>
    <general name="buoyancy_2_fwd" site="buoyancy_2_fwd_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="1.32605e+07 -1.36956e+06"/>
    <general name="hydrodynamic_viscous_2_fwd" site="hydrodynamic_viscous_2_fwd_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="0 0 -112500"/>
    <general name="buoyancy_3_aft" site="buoyancy_3_aft_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="1.52219e+07 -1.49521e+06"/>
    <general name="hydrodynamic_viscous_3_aft" site="hydrodynamic_viscous_3_aft_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="0 0 -137500"/>
    <general name="buoyancy_3_fwd" site="buoyancy_3_fwd_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="1.61594e+07 -1.49521e+06"/>
    <general name="hydrodynamic_viscous_3_fwd" site="hydrodynamic_viscous_3_fwd_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="0 0 -137500"/>
    <general name="buoyancy_4_aft" site="buoyancy_4_aft_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="1.72933e+07 -1.5706e+06"/>
    <general name="hydrodynamic_viscous_4_aft" site="hydrodynamic_viscous_4_aft_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="0 0 -150000"/>
    <general name="buoyancy_4_fwd" site="buoyancy_4_fwd_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="1.72752e+07 -1.5706e+06"/>
    <general name="hydrodynamic_viscous_4_fwd" site="hydrodynamic_viscous_4_fwd_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="0 0 -150000"/>
    <general name="buoyancy_5_aft" site="buoyancy_5_aft_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="1.75383e+07 -1.59573e+06"/>
    <general name="hydrodynamic_viscous_5_aft" site="hydrodynamic_viscous_5_aft_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="0 0 -150000"/>
    <general name="buoyancy_5_fwd" site="buoyancy_5_fwd_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="1.75205e+07 -1.59573e+06"/>
    <general name="hydrodynamic_viscous_5_fwd" site="hydrodynamic_viscous_5_fwd_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="0 0 -150000"/>
    <general name="buoyancy+hydrodynamic_viscous_6_aft" site="buoyancy+hydrodynamic_viscous_6_aft_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="1.77038e+07 -1.60829e+06 -150000"/>
    <general name="buoyancy+hydrodynamic_viscous_6_fwd" site="buoyancy+hydrodynamic_viscous_6_fwd_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="1.78453e+07 -1.60829e+06 -150000"/>
    <general name="buoyancy+hydrodynamic_viscous_7_aft" site="buoyancy+hydrodynamic_viscous_7_aft_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="1.79489e+07 -1.60829e+06 -150000"/>
    <general name="buoyancy+hydrodynamic_viscous_7_fwd" site="buoyancy+hydrodynamic_viscous_7_fwd_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="1.80905e+07 -1.60829e+06 -150000"/>
    <general name="buoyancy+hydrodynamic_viscous_8_aft" site="buoyancy+hydrodynamic_viscous_8_aft_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="1.81423e+07 -1.60829e+06 -150000"/>
    <general name="buoyancy+hydrodynamic_viscous_8_fwd" site="buoyancy+hydrodynamic_viscous_8_fwd_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="1.81423e+07 -1.60829e+06 -150000"/>
    <general name="buoyancy+hydrodynamic_viscous_9_aft" site="buoyancy+hydrodynamic_viscous_9_aft_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="1.81423e+07 -1.60829e+06 -150000"/>
    <general name="buoyancy+hydrodynamic_viscous_9_fwd" site="buoyancy+hydrodynamic_viscous_9_fwd_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="1.81423e+07 -1.60829e+06 -150000"/>
    <general name="buoyancy+hydrodynamic_viscous_10_aft" site="buoyancy+hydrodynamic_viscous_10_aft_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="1.81423e+07 -1.60829e+06 -150000"/>
    <general name="buoyancy+hydrodynamic_viscous_10_fwd" site="buoyancy+hydrodynamic_viscous_10_fwd_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="1.81423e+07 -1.60829e+06 -150000"/>
    <general name="buoyancy+hydrodynamic_viscous_11_aft" site="buoyancy+hydrodynamic_viscous_11_aft_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="1.81423e+07 -1.60829e+06 -150000"/>
    <general name="buoyancy+hydrodynamic_viscous_11_fwd" site="buoyancy+hydrodynamic_viscous_11_fwd_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="1.81423e+07 -1.60829e+06 -150000"/>
    <general name="buoyancy+hydrodynamic_viscous_12_aft" site="buoyancy+hydrodynamic_viscous_12_aft_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="1.80905e+07 -1.60829e+06 -150000"/>
    <general name="buoyancy+hydrodynamic_viscous_12_fwd" site="buoyancy+hydrodynamic_viscous_12_fwd_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="1.79489e+07 -1.60829e+06 -150000"/>
    <general name="buoyancy+hydrodynamic_viscous_13_aft" site="buoyancy+hydrodynamic_viscous_13_aft_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="1.78453e+07 -1.60829e+06 -150000"/>
    <general name="buoyancy+hydrodynamic_viscous_13_fwd" site="buoyancy+hydrodynamic_viscous_13_fwd_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="1.77038e+07 -1.60829e+06 -150000"/>
    <general name="buoyancy_14_aft" site="buoyancy_14_aft_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="1.72368e+07 -1.58316e+06"/>
    <general name="hydrodynamic_viscous_14_aft" site="hydrodynamic_viscous_14_aft_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="0 0 -150000"/>
    <general name="buoyancy_14_fwd" site="buoyancy_14_fwd_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="1.68413e+07 -1.58316e+06"/>
    <general name="hydrodynamic_viscous_14_fwd" site="hydrodynamic_viscous_14_fwd_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="0 0 -150000"/>
    <general name="buoyancy_15_aft" site="buoyancy_15_aft_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="1.60174e+07 -1.5329e+06"/>
    <general name="hydrodynamic_viscous_15_aft" site="hydrodynamic_viscous_15_aft_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="0 0 -150000"/>
    <general name="buoyancy_15_fwd" site="buoyancy_15_fwd_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="1.5609e+07 -1.5329e+06"/>
    <general name="hydrodynamic_viscous_15_fwd" site="hydrodynamic_viscous_15_fwd_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="0 0 -150000"/>
    <general name="buoyancy_16_aft" site="buoyancy_16_aft_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="1.39193e+07 -1.40725e+06"/>
    <general name="hydrodynamic_viscous_16_aft" site="hydrodynamic_viscous_16_aft_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="0 0 -137500"/>
    <general name="buoyancy_16_fwd" site="buoyancy_16_fwd_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="1.3049e+07 -1.40725e+06"/>
    <general name="hydrodynamic_viscous_16_fwd" site="hydrodynamic_viscous_16_fwd_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="0 0 -137500"/>
    <general name="buoyancy_17_aft" site="buoyancy_17_aft_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="1.05596e+07 -1.20622e+06"/>
    <general name="hydrodynamic_viscous_17_aft" site="hydrodynamic_viscous_17_aft_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="0 0 -112500"/>
    <general name="buoyancy_17_fwd" site="buoyancy_17_fwd_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="9.54402e+06 -1.20622e+06"/>
    <general name="hydrodynamic_viscous_17_fwd" site="hydrodynamic_viscous_17_fwd_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="0 0 -112500"/>
    <general name="buoyancy_18_aft" site="buoyancy_18_aft_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="6.66028e+06 -879534"/>
    <general name="hydrodynamic_viscous_18_aft" site="hydrodynamic_viscous_18_aft_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="0 0 -75000"/>
    <general name="buoyancy_18_fwd" site="buoyancy_18_fwd_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="6.82386e+06 -879534"/>
    <general name="hydrodynamic_viscous_18_fwd" site="hydrodynamic_viscous_18_fwd_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="0 0 -75000"/>
    <general name="buoyancy_19_aft" site="buoyancy_19_aft_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="3.38001e+06 -427202"/>
    <general name="hydrodynamic_viscous_19_aft" site="hydrodynamic_viscous_19_aft_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="0 0 -25000"/>
    <general name="buoyancy_19_fwd" site="buoyancy_19_fwd_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="3.72981e+06 -427202"/>
    <general name="hydrodynamic_viscous_19_fwd" site="hydrodynamic_viscous_19_fwd_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="0 0 -25000"/>
  </actuator>

  <sensor>
    <jointpos joint="bend_0" name="bend_0_angle"/>
    <jointvel joint="bend_0" name="bend_0_rate"/>
    <jointpos joint="bend_1" name="bend_1_angle"/>
    <jointvel joint="bend_1" name="bend_1_rate"/>
    <jointpos joint="bend_2" name="bend_2_angle"/>
    <jointvel joint="bend_2" name="bend_2_rate"/>
    <jointpos joint="bend_3" name="bend_3_angle"/>
    <jointvel joint="bend_3" name="bend_3_rate"/>
    <jointpos joint="bend_4" name="bend_4_angle"/>
    <jointvel joint="bend_4" name="bend_4_rate"/>
    <jointpos joint="bend_5" name="bend_5_angle"/>
    <jointvel joint="bend_5" name="bend_5_rate"/>
    <jointpos joint="bend_6" name="bend_6_angle"/>
    <jointvel joint="bend_6" name="bend_6_rate"/>
    <jointpos joint="bend_7" name="bend_7_angle"/>
    <jointvel joint="bend_7" name="bend_7_rate"/>
    <jointpos joint="bend_8" name="bend_8_angle"/>
    <jointvel joint="bend_8" name="bend_8_rate"/>
    <jointpos joint="bend_9" name="bend_9_angle"/>
    <jointvel joint="bend_9" name="bend_9_rate"/>
    <jointpos joint="bend_10" name="bend_10_angle"/>
    <jointvel joint="bend_10" name="bend_10_rate"/>
    <jointpos joint="bend_11" name="bend_11_angle"/>
    <jointvel joint="bend_11" name="bend_11_rate"/>
    <jointpos joint="bend_12" name="bend_12_angle"/>
    <jointvel joint="bend_12" name="bend_12_rate"/>
    <jointpos joint="bend_13" name="bend_13_angle"/>
    <jointvel joint="bend_13" name="bend_13_rate"/>
    <jointpos joint="bend_14" name="bend_14_angle"/>
    <jointvel joint="bend_14" name="bend_14_rate"/>
    <jointpos joint="bend_15" name="bend_15_angle"/>
    <jointvel joint="bend_15" name="bend_15_rate"/>
    <jointpos joint="bend_16" name="bend_16_angle"/>
    <jointvel joint="bend_16" name="bend_16_rate"/>
    <jointpos joint="bend_17" name="bend_17_angle"/>
    <jointvel joint="bend_17" name="bend_17_rate"/>
    <jointpos joint="bend_18" name="bend_18_angle"/>
    <jointvel joint="bend_18" name="bend_18_rate"/>
  </sensor>
  <keyframe>
    <key name="rest" qpos="-1.3342614175023922e-06 6.75653162151123e-08 -1.764478669117996e-10 -6.263934780071569e-10 -3.3533479220078113e-10 -6.496772711092643e-10 1.4811674359982993e-09 -6.984166123443077e-10 1.1432068251212376e-09 -5.272350304228733e-10 8.816134598395e-10 -5.859187274568439e-10 3.191954203682479e-09 -3.713572039901556e-10 1.3348847704639462e-09 -2.758308479945306e-10 1.3479331503528321e-09 -1.549205903634266e-10 6.440795727910326e-10 -4.2310458681164765e-11 -1.5279736117253207e-10 -6.132273036282914e-10 -2.6562497099165785e-10 -5.962405739093025e-10 -5.161688752978062e-10 -5.656352452279985e-10 -3.0150223606133494e-09 -5.089126324124691e-10 -3.637442599308393e-09 -1.463674492213802e-10 -2.413961559312627e-09 1.508047116128045e-10 9.09915260761912e-10 2.9320372882568224e-10 1.781635039397929e-09 3.3129566749229524e-10 1.966219048266774e-09 9.31659633249287e-11 4.4115092149649276e-10 4.514296402339114e-11"/>
  </keyframe>
</mujoco>
