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
              <site name="buoyancy+hydrodynamic_viscous_14_aft_site" class="spring_site" pos="-2.91309 0 0"/>
              <site name="buoyancy+hydrodynamic_viscous_14_mid_site" class="spring_site" pos="-0.0131669 0 0"/>
              <site name="buoyancy+hydrodynamic_viscous_14_fwd_site" class="spring_site" pos="2.88675 0 0"/>
              <body name="segment_15" pos="10 0 0">
                <inertial pos="-0.0645995 0 0" mass="3225000" diaginertia="5.10369e+07 2.68615e+07 2.68615e+07"/>
                <joint name="shear_14" class="shear" stiffness="1.49944e+10" pos="-5 0 0"/>
                <joint name="bend_14" class="bend" stiffness="1.5502e+12" damping="6.20079e+09" pos="-5 0 0"/>
                <geom name="segment_15_visual" class="visual" size="4.9 16 9" pos="0 0 -2"/>
                <site name="segment_15_centre" class="instrument"/>
                <site name="joint_14" class="instrument" pos="-5 0 0"/>
                <site name="buoyancy+hydrodynamic_viscous_15_aft_site" class="spring_site" pos="-2.91394 0 0"/>
                <site name="buoyancy+hydrodynamic_viscous_15_mid_site" class="spring_site" pos="-0.0135966 0 0"/>
                <site name="buoyancy+hydrodynamic_viscous_15_fwd_site" class="spring_site" pos="2.88675 0 0"/>
                <body name="segment_16" pos="10 0 0">
                  <inertial pos="-0.212121 0 0" mass="2750000" diaginertia="4.33066e+07 2.27929e+07 2.27929e+07"/>
                  <joint name="shear_15" class="shear" stiffness="1.38609e+10" pos="-5 0 0"/>
                  <joint name="bend_15" class="bend" stiffness="1.33561e+12" damping="5.34246e+09" pos="-5 0 0"/>
                  <geom name="segment_16_visual" class="visual" size="4.9 16 9" pos="0 0 -2"/>
                  <site name="segment_16_centre" class="instrument"/>
                  <site name="joint_15" class="instrument" pos="-5 0 0"/>
                  <site name="buoyancy+hydrodynamic_viscous_16_aft_site" class="spring_site" pos="-3.03429 0 0"/>
                  <site name="buoyancy+hydrodynamic_viscous_16_mid_site" class="spring_site" pos="-0.13452 0 0"/>
                  <site name="buoyancy+hydrodynamic_viscous_16_fwd_site" class="spring_site" pos="2.76525 0 0"/>
                  <body name="segment_17" pos="10 0 0">
                    <inertial pos="-0.284553 0 0" mass="2050000" diaginertia="3.2143e+07 1.69173e+07 1.69173e+07"/>
                    <joint name="shear_16" class="shear" stiffness="1.19722e+10" pos="-5 0 0"/>
                    <joint name="bend_16" class="bend" stiffness="1.0816e+12" damping="4.32639e+09" pos="-5 0 0"/>
                    <geom name="segment_17_visual" class="visual" size="4.9 16 9" pos="0 0 -2"/>
                    <site name="segment_17_centre" class="instrument"/>
                    <site name="joint_16" class="instrument" pos="-5 0 0"/>
                    <site name="buoyancy+hydrodynamic_viscous_17_aft_site" class="spring_site" pos="-3.06599 0 0"/>
                    <site name="buoyancy+hydrodynamic_viscous_17_mid_site" class="spring_site" pos="-0.160736 0 0"/>
                    <site name="buoyancy+hydrodynamic_viscous_17_fwd_site" class="spring_site" pos="2.74452 0 0"/>
                    <body name="segment_18" pos="10 0 0">
                      <inertial pos="-0.393939 0 0" mass="1375000" diaginertia="2.13654e+07 1.12449e+07 1.12449e+07"/>
                      <joint name="shear_17" class="shear" stiffness="9.96658e+09" pos="-5 0 0"/>
                      <joint name="bend_17" class="bend" stiffness="8.29071e+11" damping="3.31628e+09" pos="-5 0 0"/>
                      <geom name="segment_18_visual" class="visual" size="4.9 16 9" pos="0 0 -2"/>
                      <site name="segment_18_centre" class="instrument"/>
                      <site name="joint_17" class="instrument" pos="-5 0 0"/>
                      <site name="buoyancy+hydrodynamic_viscous_18_aft_site" class="spring_site" pos="-3.38834 0 0"/>
                      <site name="buoyancy+hydrodynamic_viscous_18_mid_site" class="spring_site" pos="-0.481077 0 0"/>
                      <site name="buoyancy+hydrodynamic_viscous_18_fwd_site" class="spring_site" pos="2.42619 0 0"/>
                      <body name="segment_19" pos="10 0 0">
                        <inertial pos="-0.747126 0 0" mass="725000" diaginertia="1.07102e+07 5.63697e+06 5.63697e+06"/>
                        <joint name="shear_18" class="shear" stiffness="7.95816e+09" pos="-5 0 0"/>
                        <joint name="bend_18" class="bend" stiffness="6.15207e+11" damping="2.46083e+09" pos="-5 0 0"/>
                        <geom name="segment_19_visual" class="visual" size="4.9 16 9" pos="0 0 -2"/>
                        <site name="segment_19_centre" class="instrument"/>
                        <site name="joint_18" class="instrument" pos="-5 0 0"/>
                        <site name="buoyancy+hydrodynamic_viscous_19_aft_site" class="spring_site" pos="-4.02369 0 0"/>
                        <site name="buoyancy+hydrodynamic_viscous_19_mid_site" class="spring_site" pos="-1.07872 0 0"/>
                        <site name="buoyancy+hydrodynamic_viscous_19_fwd_site" class="spring_site" pos="1.86624 0 0"/>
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
                <site name="buoyancy+hydrodynamic_viscous_5_aft_site" class="spring_site" pos="-2.88675 0 0"/>
                <site name="buoyancy+hydrodynamic_viscous_5_mid_site" class="spring_site" pos="0.00654676 0 0"/>
                <site name="buoyancy+hydrodynamic_viscous_5_fwd_site" class="spring_site" pos="2.89984 0 0"/>
                <body name="segment_4" pos="-10 0 0">
                  <inertial pos="0.0118203 0 0" mass="3525000" diaginertia="5.58116e+07 2.93745e+07 2.93745e+07"/>
                  <joint name="shear_4" class="shear" stiffness="1.54987e+10" pos="5 0 0" axis="0 0 -1"/>
                  <joint name="bend_4" class="bend" stiffness="1.603e+12" damping="6.41199e+09" pos="5 0 0" axis="0 -1 0"/>
                  <geom name="segment_4_visual" class="visual" size="4.9 16 9" pos="0 0 -2"/>
                  <site name="segment_4_centre" class="instrument"/>
                  <site name="joint_3" class="instrument" pos="-5 0 0"/>
                  <site name="buoyancy+hydrodynamic_viscous_4_aft_site" class="spring_site" pos="-2.88675 0 0"/>
                  <site name="buoyancy+hydrodynamic_viscous_4_mid_site" class="spring_site" pos="0.00665127 0 0"/>
                  <site name="buoyancy+hydrodynamic_viscous_4_fwd_site" class="spring_site" pos="2.90005 0 0"/>
                  <body name="segment_3" pos="-10 0 0">
                    <inertial pos="0.15625 0 0" mass="3200000" diaginertia="5.05182e+07 2.65885e+07 2.65885e+07"/>
                    <joint name="shear_3" class="shear" stiffness="1.4869e+10" pos="5 0 0" axis="0 0 -1"/>
                    <joint name="bend_3" class="bend" stiffness="1.4335e+12" damping="5.734e+09" pos="5 0 0" axis="0 -1 0"/>
                    <geom name="segment_3_visual" class="visual" size="4.9 16 9" pos="0 0 -2"/>
                    <site name="segment_3_centre" class="instrument"/>
                    <site name="joint_2" class="instrument" pos="-5 0 0"/>
                    <site name="buoyancy+hydrodynamic_viscous_3_aft_site" class="spring_site" pos="-2.81587 0 0"/>
                    <site name="buoyancy+hydrodynamic_viscous_3_mid_site" class="spring_site" pos="0.109207 0 0"/>
                    <site name="buoyancy+hydrodynamic_viscous_3_fwd_site" class="spring_site" pos="3.03429 0 0"/>
                    <body name="segment_2" pos="-10 0 0">
                      <inertial pos="0.192308 0 0" mass="2600000" diaginertia="4.0984e+07 2.15705e+07 2.15705e+07"/>
                      <joint name="shear_2" class="shear" stiffness="1.34861e+10" pos="5 0 0" axis="0 0 -1"/>
                      <joint name="bend_2" class="bend" stiffness="1.18555e+12" damping="4.74219e+09" pos="5 0 0" axis="0 -1 0"/>
                      <geom name="segment_2_visual" class="visual" size="4.9 16 9" pos="0 0 -2"/>
                      <site name="segment_2_centre" class="instrument"/>
                      <site name="joint_1" class="instrument" pos="-5 0 0"/>
                      <site name="buoyancy+hydrodynamic_viscous_2_aft_site" class="spring_site" pos="-2.80929 0 0"/>
                      <site name="buoyancy+hydrodynamic_viscous_2_mid_site" class="spring_site" pos="0.128352 0 0"/>
                      <site name="buoyancy+hydrodynamic_viscous_2_fwd_site" class="spring_site" pos="3.06599 0 0"/>
                      <body name="segment_1" pos="-10 0 0">
                        <inertial pos="0.377778 0 0" mass="1875000" diaginertia="2.91791e+07 1.53574e+07 1.53574e+07"/>
                        <joint name="shear_1" class="shear" stiffness="1.19158e+10" pos="5 0 0" axis="0 0 -1"/>
                        <joint name="bend_1" class="bend" stiffness="9.33166e+11" damping="3.73266e+09" pos="5 0 0" axis="0 -1 0"/>
                        <geom name="segment_1_visual" class="visual" size="4.9 16 9" pos="0 0 -2"/>
                        <site name="segment_1_centre" class="instrument"/>
                        <site name="joint_0" class="instrument" pos="-5 0 0"/>
                        <site name="buoyancy+hydrodynamic_viscous_1_aft_site" class="spring_site" pos="-2.61583 0 0"/>
                        <site name="buoyancy+hydrodynamic_viscous_1_mid_site" class="spring_site" pos="0.386259 0 0"/>
                        <site name="buoyancy+hydrodynamic_viscous_1_fwd_site" class="spring_site" pos="3.38834 0 0"/>
                        <body name="segment_0" pos="-10 0 0">
                          <inertial pos="0.691057 0 0" mass="1025000" diaginertia="1.52991e+07 8.05217e+06 8.05217e+06"/>
                          <joint name="shear_0" class="shear" stiffness="9.96658e+09" pos="5 0 0" axis="0 0 -1"/>
                          <joint name="bend_0" class="bend" stiffness="7.19544e+11" damping="2.87818e+09" pos="5 0 0" axis="0 -1 0"/>
                          <geom name="segment_0_visual" class="visual" size="4.9 16 9" pos="0 0 -2"/>
                          <site name="segment_0_centre" class="instrument"/>
                          <site name="buoyancy+hydrodynamic_viscous_0_aft_site" class="spring_site" pos="-2.48577 0 0"/>
                          <site name="buoyancy+hydrodynamic_viscous_0_mid_site" class="spring_site" pos="0.76896 0 0"/>
                          <site name="buoyancy+hydrodynamic_viscous_0_fwd_site" class="spring_site" pos="4.02369 0 0"/>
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
    <general name="buoyancy+hydrodynamic_viscous_0_aft" site="buoyancy+hydrodynamic_viscous_0_aft_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="3.96268e+06 -707715 -8117.51"/>
    <general name="buoyancy+hydrodynamic_viscous_0_mid" site="buoyancy+hydrodynamic_viscous_0_mid_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="2.36704e+06 -330545 -19974.2"/>
    <general name="buoyancy+hydrodynamic_viscous_0_fwd" site="buoyancy+hydrodynamic_viscous_0_fwd_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="3.72209e+06 -519771 -21908.3"/>
    <general name="buoyancy+hydrodynamic_viscous_1_aft" site="buoyancy+hydrodynamic_viscous_1_aft_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="8.44405e+06 -1.08704e+06 -62788.6"/>
    <general name="buoyancy+hydrodynamic_viscous_1_mid" site="buoyancy+hydrodynamic_viscous_1_mid_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="1.55132e+06 -183258 -15963.9"/>
    <general name="buoyancy+hydrodynamic_viscous_1_fwd" site="buoyancy+hydrodynamic_viscous_1_fwd_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="8.3921e+06 -991362 -71247.5"/>
    <general name="buoyancy+hydrodynamic_viscous_2_aft" site="buoyancy+hydrodynamic_viscous_2_aft_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="1.20108e+07 -1.34622e+06 -106055"/>
    <general name="buoyancy+hydrodynamic_viscous_2_mid" site="buoyancy+hydrodynamic_viscous_2_mid_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="920541 -95074.8 -8537.49"/>
    <general name="buoyancy+hydrodynamic_viscous_2_fwd" site="buoyancy+hydrodynamic_viscous_2_fwd_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="1.25659e+07 -1.29783e+06 -110408"/>
    <general name="buoyancy+hydrodynamic_viscous_3_aft" site="buoyancy+hydrodynamic_viscous_3_aft_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="1.50112e+07 -1.47572e+06 -131591"/>
    <general name="buoyancy+hydrodynamic_viscous_3_mid" site="buoyancy+hydrodynamic_viscous_3_mid_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="854168 -79034.9 -7840.13"/>
    <general name="buoyancy+hydrodynamic_viscous_3_fwd" site="buoyancy+hydrodynamic_viscous_3_fwd_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="1.55159e+07 -1.43566e+06 -135569"/>
    <general name="buoyancy+hydrodynamic_viscous_4_aft" site="buoyancy+hydrodynamic_viscous_4_aft_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="1.71737e+07 -1.55973e+06 -149657"/>
    <general name="buoyancy+hydrodynamic_viscous_4_mid" site="buoyancy+hydrodynamic_viscous_4_mid_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="159380 -14475.1 -1376.09"/>
    <general name="buoyancy+hydrodynamic_viscous_4_fwd" site="buoyancy+hydrodynamic_viscous_4_fwd_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="1.72354e+07 -1.56699e+06 -148967"/>
    <general name="buoyancy+hydrodynamic_viscous_5_aft" site="buoyancy+hydrodynamic_viscous_5_aft_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="1.74189e+07 -1.58486e+06 -149662"/>
    <general name="buoyancy+hydrodynamic_viscous_5_mid" site="buoyancy+hydrodynamic_viscous_5_mid_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="159099 -14475.6 -1354.57"/>
    <general name="buoyancy+hydrodynamic_viscous_5_fwd" site="buoyancy+hydrodynamic_viscous_5_fwd_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="1.74808e+07 -1.59212e+06 -148983"/>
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
    <general name="buoyancy+hydrodynamic_viscous_14_aft" site="buoyancy+hydrodynamic_viscous_14_aft_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="1.71603e+07 -1.57597e+06 -147963"/>
    <general name="buoyancy+hydrodynamic_viscous_14_mid" site="buoyancy+hydrodynamic_viscous_14_mid_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="307270 -28884.7 -2711.89"/>
    <general name="buoyancy+hydrodynamic_viscous_14_fwd" site="buoyancy+hydrodynamic_viscous_14_fwd_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="1.66105e+07 -1.56146e+06 -149325"/>
    <general name="buoyancy+hydrodynamic_viscous_15_aft" site="buoyancy+hydrodynamic_viscous_15_aft_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="1.59443e+07 -1.52572e+06 -147897"/>
    <general name="buoyancy+hydrodynamic_viscous_15_mid" site="buoyancy+hydrodynamic_viscous_15_mid_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="294079 -28880.4 -2799.56"/>
    <general name="buoyancy+hydrodynamic_viscous_15_fwd" site="buoyancy+hydrodynamic_viscous_15_fwd_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="1.53881e+07 -1.51121e+06 -149303"/>
    <general name="buoyancy+hydrodynamic_viscous_16_aft" site="buoyancy+hydrodynamic_viscous_16_aft_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="1.36973e+07 -1.38481e+06 -136704"/>
    <general name="buoyancy+hydrodynamic_viscous_16_mid" site="buoyancy+hydrodynamic_viscous_16_mid_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="295488 -29874.2 -3204.63"/>
    <general name="buoyancy+hydrodynamic_viscous_16_fwd" site="buoyancy+hydrodynamic_viscous_16_fwd_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="1.29755e+07 -1.39983e+06 -135092"/>
    <general name="buoyancy+hydrodynamic_viscous_17_aft" site="buoyancy+hydrodynamic_viscous_17_aft_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="1.03226e+07 -1.17914e+06 -111569"/>
    <general name="buoyancy+hydrodynamic_viscous_17_mid" site="buoyancy+hydrodynamic_viscous_17_mid_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="315233 -36008.9 -3755.17"/>
    <general name="buoyancy+hydrodynamic_viscous_17_fwd" site="buoyancy+hydrodynamic_viscous_17_fwd_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="9.46581e+06 -1.19728e+06 -109676"/>
    <general name="buoyancy+hydrodynamic_viscous_18_aft" site="buoyancy+hydrodynamic_viscous_18_aft_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="6.30377e+06 -832454 -73177.1"/>
    <general name="buoyancy+hydrodynamic_viscous_18_mid" site="buoyancy+hydrodynamic_viscous_18_mid_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="472455 -62390.8 -7488.5"/>
    <general name="buoyancy+hydrodynamic_viscous_18_fwd" site="buoyancy+hydrodynamic_viscous_18_fwd_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="6.70792e+06 -864223 -69334.4"/>
    <general name="buoyancy+hydrodynamic_viscous_19_aft" site="buoyancy+hydrodynamic_viscous_19_aft_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="2.73394e+06 -345544 -22001.8"/>
    <general name="buoyancy+hydrodynamic_viscous_19_mid" site="buoyancy+hydrodynamic_viscous_19_mid_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="841401 -106345 -15978.6"/>
    <general name="buoyancy+hydrodynamic_viscous_19_fwd" site="buoyancy+hydrodynamic_viscous_19_fwd_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="3.53448e+06 -402515 -12019.6"/>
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
    <key name="rest" qpos="-1.9123335631191396e-06 -9.960859011490724e-09 -6.968552192324998e-10 -3.7335344650966025e-10 -7.385310047379321e-10 -4.3666563497287245e-10 1.3502342503301107e-09 -5.048037556707831e-10 1.4415972998357728e-09 -3.192065549707823e-10 3.808449473388182e-09 -1.8586047824159314e-10 1.467551847251773e-09 1.271066417343499e-11 1.3772950829903516e-09 -8.091613523713014e-11 3.4148505059154167e-10 9.024856859799257e-12 5.916751060899363e-11 6.699634680354473e-11 -6.349193362590724e-10 -3.1602174206380033e-10 -5.5340381802635e-10 -2.6485460443634125e-10 -4.528761257530839e-10 -2.2228524272515863e-10 -2.443180749543778e-09 -1.8385633289309442e-10 -2.3939121257132434e-09 1.0906829457110324e-10 -3.541702065793447e-10 2.892780022288499e-10 2.747033788471961e-09 3.4394570296530333e-10 2.69598726469254e-09 -1.5602035708565822e-12 -4.604738806479103e-10 -8.6130890183705e-11 1.8907027514249195e-10 2.4024001366924015e-11"/>
  </keyframe>
</mujoco>
