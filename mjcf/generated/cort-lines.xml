<mujoco model="virtualrig_cort-lines">
  <!-- virtualrig cort-lines: 20 segments, written from the MjSpec at 6 significant digits; load key 'rest' for the
       rest state of this file. -->
  <!-- Radians everywhere: MuJoCo 4 reads angles as degrees unless told otherwise.  fusestatic: a body welded to
       its parent (a weight carrying added mass in air, an exciter's frame) is merged into it when the model is
       compiled, inertia combined, sites and geoms kept: fewer bodies for MuJoCo's kinematics, same dynamics. -->
  <compiler angle="radian"/>

  <option timestep="0.005" gravity="0 0 -9.80665" integrator="RK4">
    <flag contact="disable"/>
  </option>

  <statistic extent="301.295" center="150.647 0 0"/>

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
      <site size="0.753237 0 0" group="2" rgba="1 0.8 0 1"/>
    </default>
    <default class="spring_site">
      <site size="0.753237 0 0" group="3" rgba="0.2 0.8 0.3 1"/>
    </default>
  </default>

  <asset>
    <material name="hull" rgba="0.55 0.25 0.2 1"/>
    <material name="weight" rgba="0.35 0.35 0.38 1"/>
  </asset>

  <worldbody>
    <site name="ground_reference" class="spring_site"/>
    <body name="segment_10" pos="158.18 0 0">
      <inertial pos="-2.84217e-14 0 0" mass="4.02982e+06" diaginertia="1.44804e+08 7.62127e+07 7.62127e+07"/>
      <joint name="root_heave" type="slide"/>
      <joint name="root_pitch" pos="-7.53237 0 0" axis="0 1 0"/>
      <geom name="segment_10_visual" class="visual" size="7.38172 15.941 7.4676" pos="0 0 -1.01498"/>
      <site name="segment_10_centre" class="instrument"/>
      <site name="joint_9" class="instrument" pos="-7.53237 0 0"/>
      <site name="buoyancy+hydrodynamic_viscous_10_aft_site" class="spring_site" pos="-4.34882 0 0"/>
      <site name="buoyancy+hydrodynamic_viscous_10_fwd_site" class="spring_site" pos="4.34882 0 0"/>
      <body name="segment_11" pos="15.0647 0 0">
        <inertial pos="0 0 0" mass="4.02982e+06" diaginertia="1.44804e+08 7.62127e+07 7.62127e+07"/>
        <joint name="bend_10" class="bend" stiffness="1.9767e+12" damping="4.94175e+09" pos="-7.53237 0 0"/>
        <geom name="segment_11_visual" class="visual" size="7.38172 15.941 7.4676" pos="0 0 -1.01498"/>
        <site name="segment_11_centre" class="instrument"/>
        <site name="joint_10" class="instrument" pos="-7.53237 0 0"/>
        <site name="buoyancy+hydrodynamic_viscous_11_aft_site" class="spring_site" pos="-4.34882 0 0"/>
        <site name="buoyancy+hydrodynamic_viscous_11_fwd_site" class="spring_site" pos="4.34882 0 0"/>
        <body name="segment_12" pos="15.0647 0 0">
          <inertial pos="0 0 0" mass="4.02982e+06" diaginertia="1.44804e+08 7.62127e+07 7.62127e+07"/>
          <joint name="bend_11" class="bend" stiffness="1.97049e+12" damping="4.92623e+09" pos="-7.53237 0 0"/>
          <geom name="segment_12_visual" class="visual" size="7.38172 15.941 7.4676" pos="0 0 -1.01498"/>
          <site name="segment_12_centre" class="instrument"/>
          <site name="joint_11" class="instrument" pos="-7.53237 0 0"/>
          <site name="buoyancy+hydrodynamic_viscous_12_aft_site" class="spring_site" pos="-4.34882 0 0"/>
          <site name="buoyancy+hydrodynamic_viscous_12_fwd_site" class="spring_site" pos="4.34882 0 0"/>
          <body name="segment_13" pos="15.0647 0 0">
            <inertial pos="0 0 0" mass="4.02982e+06" diaginertia="1.44804e+08 7.62127e+07 7.62127e+07"/>
            <joint name="bend_12" class="bend" stiffness="1.92718e+12" damping="4.81794e+09" pos="-7.53237 0 0"/>
            <geom name="segment_13_visual" class="visual" size="7.38172 15.941 7.4676" pos="0 0 -1.01498"/>
            <site name="segment_13_centre" class="instrument"/>
            <site name="joint_12" class="instrument" pos="-7.53237 0 0"/>
            <site name="buoyancy+hydrodynamic_viscous_13_aft_site" class="spring_site" pos="-4.34882 0 0"/>
            <site name="buoyancy+hydrodynamic_viscous_13_fwd_site" class="spring_site" pos="4.34882 0 0"/>
            <body name="segment_14" pos="15.0647 0 0">
              <inertial pos="-0.00258384 0 0" mass="4.02568e+06" diaginertia="1.44655e+08 7.61343e+07 7.61343e+07"/>
              <joint name="bend_13" class="bend" stiffness="1.86504e+12" damping="4.66261e+09" pos="-7.53237 0 0"/>
              <geom name="segment_14_visual" class="visual" size="7.38172 15.941 7.4676" pos="0 0 -1.01498"/>
              <site name="segment_14_centre" class="instrument"/>
              <site name="joint_13" class="instrument" pos="-7.53237 0 0"/>
              <site name="buoyancy+hydrodynamic_viscous_14_aft_site" class="spring_site" pos="-4.34882 0 0"/>
              <site name="buoyancy+hydrodynamic_viscous_14_fwd_site" class="spring_site" pos="4.34882 0 0"/>
              <body name="segment_15" pos="15.0647 0 0">
                <inertial pos="-0.00258917 0 0" mass="4.01739e+06" diaginertia="1.44358e+08 7.59776e+07 7.59776e+07"/>
                <joint name="bend_14" class="bend" stiffness="1.72855e+12" damping="4.32138e+09" pos="-7.53237 0 0"/>
                <geom name="segment_15_visual" class="visual" size="7.38172 15.941 7.4676" pos="0 0 -1.01498"/>
                <site name="segment_15_centre" class="instrument"/>
                <site name="joint_14" class="instrument" pos="-7.53237 0 0"/>
                <site name="buoyancy+hydrodynamic_viscous_15_aft_site" class="spring_site" pos="-4.34882 0 0"/>
                <site name="buoyancy+hydrodynamic_viscous_15_fwd_site" class="spring_site" pos="4.34882 0 0"/>
                <body name="segment_16" pos="15.0647 0 0">
                  <inertial pos="-0.0465583 0 0" mass="3.94018e+06" diaginertia="1.41567e+08 7.4509e+07 7.4509e+07"/>
                  <joint name="bend_15" class="bend" stiffness="1.56687e+12" damping="3.91718e+09" pos="-7.53237 0 0"/>
                  <geom name="segment_16_visual" class="visual" size="7.38172 15.941 7.4676" pos="0 0 -1.01498"/>
                  <site name="segment_16_centre" class="instrument"/>
                  <site name="joint_15" class="instrument" pos="-7.53237 0 0"/>
                  <site name="buoyancy+hydrodynamic_viscous_16_aft_site" class="spring_site" pos="-4.36776 0 0"/>
                  <site name="buoyancy+hydrodynamic_viscous_16_mid_site" class="spring_site" pos="-0.00947198 0 0"/>
                  <site name="buoyancy+hydrodynamic_viscous_16_fwd_site" class="spring_site" pos="4.34882 0 0"/>
                  <body name="segment_17" pos="15.0647 0 0">
                    <inertial pos="-0.0483515 0 0" mass="3.79405e+06" diaginertia="1.36316e+08 7.1745e+07 7.1745e+07"/>
                    <joint name="bend_16" class="bend" stiffness="1.33045e+12" damping="3.32613e+09" pos="-7.53237 0 0"/>
                    <geom name="segment_17_visual" class="visual" size="7.38172 15.941 7.4676" pos="0 0 -1.01498"/>
                    <site name="segment_17_centre" class="instrument"/>
                    <site name="joint_16" class="instrument" pos="-7.53237 0 0"/>
                    <site name="buoyancy+hydrodynamic_viscous_17_aft_site" class="spring_site" pos="-4.36805 0 0"/>
                    <site name="buoyancy+hydrodynamic_viscous_17_mid_site" class="spring_site" pos="-0.0096171 0 0"/>
                    <site name="buoyancy+hydrodynamic_viscous_17_fwd_site" class="spring_site" pos="4.34882 0 0"/>
                    <body name="segment_18" pos="15.0647 0 0">
                      <inertial pos="-0.293167 0 0" mass="3.33194e+06" diaginertia="1.19183e+08 6.2728e+07 6.2728e+07"/>
                      <joint name="bend_17" class="bend" stiffness="1.08249e+12" damping="2.70622e+09" pos="-7.53237 0 0"/>
                      <geom name="segment_18_visual" class="visual" size="7.38172 15.941 7.4676" pos="0 0 -1.01498"/>
                      <site name="segment_18_centre" class="instrument"/>
                      <site name="joint_17" class="instrument" pos="-7.53237 0 0"/>
                      <site name="buoyancy+hydrodynamic_viscous_18_aft_site" class="spring_site" pos="-4.59063 0 0"/>
                      <site name="buoyancy+hydrodynamic_viscous_18_mid_site" class="spring_site" pos="-0.12091 0 0"/>
                      <site name="buoyancy+hydrodynamic_viscous_18_fwd_site" class="spring_site" pos="4.34882 0 0"/>
                      <body name="segment_19" pos="15.0647 0 0">
                        <inertial pos="-0.382487 0 0" mass="2.55385e+06" diaginertia="9.10581e+07 4.79253e+07 4.79253e+07"/>
                        <joint name="bend_18" class="bend" stiffness="8.34006e+11" damping="2.08502e+09" pos="-7.53237 0 0"/>
                        <geom name="segment_19_visual" class="visual" size="7.38172 15.941 7.4676" pos="0 0 -1.01498"/>
                        <site name="segment_19_centre" class="instrument"/>
                        <site name="joint_18" class="instrument" pos="-7.53237 0 0"/>
                        <site name="buoyancy+hydrodynamic_viscous_19_aft_site" class="spring_site" pos="-4.64824 0 0"/>
                        <site name="buoyancy+hydrodynamic_viscous_19_mid_site" class="spring_site" pos="-0.149715 0 0"/>
                        <site name="buoyancy+hydrodynamic_viscous_19_fwd_site" class="spring_site" pos="4.34882 0 0"/>
                      </body>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
      <body name="segment_9" pos="-15.0647 0 0">
        <inertial pos="-2.84217e-14 0 0" mass="4.02982e+06" diaginertia="1.44804e+08 7.62127e+07 7.62127e+07"/>
        <joint name="bend_9" class="bend" stiffness="1.9767e+12" damping="4.94175e+09" pos="7.53237 0 0" axis="0 -1 0"/>
        <geom name="segment_9_visual" class="visual" size="7.38172 15.941 7.4676" pos="0 0 -1.01498"/>
        <site name="segment_9_centre" class="instrument"/>
        <site name="joint_8" class="instrument" pos="-7.53237 0 0"/>
        <site name="buoyancy+hydrodynamic_viscous_9_aft_site" class="spring_site" pos="-4.34882 0 0"/>
        <site name="buoyancy+hydrodynamic_viscous_9_fwd_site" class="spring_site" pos="4.34882 0 0"/>
        <body name="segment_8" pos="-15.0647 0 0">
          <inertial pos="0 0 0" mass="4.02982e+06" diaginertia="1.44804e+08 7.62127e+07 7.62127e+07"/>
          <joint name="bend_8" class="bend" stiffness="1.9767e+12" damping="4.94175e+09" pos="7.53237 0 0" axis="0 -1 0"/>
          <geom name="segment_8_visual" class="visual" size="7.38172 15.941 7.4676" pos="0 0 -1.01498"/>
          <site name="segment_8_centre" class="instrument"/>
          <site name="joint_7" class="instrument" pos="-7.53237 0 0"/>
          <site name="buoyancy+hydrodynamic_viscous_8_aft_site" class="spring_site" pos="-4.34882 0 0"/>
          <site name="buoyancy+hydrodynamic_viscous_8_fwd_site" class="spring_site" pos="4.34882 0 0"/>
          <body name="segment_7" pos="-15.0647 0 0">
            <inertial pos="0 0 0" mass="4.02982e+06" diaginertia="1.44804e+08 7.62127e+07 7.62127e+07"/>
            <joint name="bend_7" class="bend" stiffness="1.9767e+12" damping="4.94175e+09" pos="7.53237 0 0" axis="0 -1 0"/>
            <geom name="segment_7_visual" class="visual" size="7.38172 15.941 7.4676" pos="0 0 -1.01498"/>
            <site name="segment_7_centre" class="instrument"/>
            <site name="joint_6" class="instrument" pos="-7.53237 0 0"/>
            <site name="buoyancy+hydrodynamic_viscous_7_aft_site" class="spring_site" pos="-4.34882 0 0"/>
            <site name="buoyancy+hydrodynamic_viscous_7_fwd_site" class="spring_site" pos="4.34882 0 0"/>
            <body name="segment_6" pos="-15.0647 0 0">
              <inertial pos="1.42109e-14 0 0" mass="4.02982e+06" diaginertia="1.44804e+08 7.62127e+07 7.62127e+07"/>
              <joint name="bend_6" class="bend" stiffness="1.9767e+12" damping="4.94175e+09" pos="7.53237 0 0" axis="0 -1 0"/>
              <geom name="segment_6_visual" class="visual" size="7.38172 15.941 7.4676" pos="0 0 -1.01498"/>
              <site name="segment_6_centre" class="instrument"/>
              <site name="joint_5" class="instrument" pos="-7.53237 0 0"/>
              <site name="buoyancy+hydrodynamic_viscous_6_aft_site" class="spring_site" pos="-4.34882 0 0"/>
              <site name="buoyancy+hydrodynamic_viscous_6_fwd_site" class="spring_site" pos="4.34882 0 0"/>
              <body name="segment_5" pos="-15.0647 0 0">
                <inertial pos="0.00258384 0 0" mass="4.02568e+06" diaginertia="1.44655e+08 7.61343e+07 7.61343e+07"/>
                <joint name="bend_5" class="bend" stiffness="1.95787e+12" damping="4.89468e+09" pos="7.53237 0 0" axis="0 -1 0"/>
                <geom name="segment_5_visual" class="visual" size="7.38172 15.941 7.4676" pos="0 0 -1.01498"/>
                <site name="segment_5_centre" class="instrument"/>
                <site name="joint_4" class="instrument" pos="-7.53237 0 0"/>
                <site name="buoyancy+hydrodynamic_viscous_5_aft_site" class="spring_site" pos="-4.34882 0 0"/>
                <site name="buoyancy+hydrodynamic_viscous_5_fwd_site" class="spring_site" pos="4.34882 0 0"/>
                <body name="segment_4" pos="-15.0647 0 0">
                  <inertial pos="0.00258917 0 0" mass="4.01739e+06" diaginertia="1.44358e+08 7.59776e+07 7.59776e+07"/>
                  <joint name="bend_4" class="bend" stiffness="1.82745e+12" damping="4.56862e+09" pos="7.53237 0 0" axis="0 -1 0"/>
                  <geom name="segment_4_visual" class="visual" size="7.38172 15.941 7.4676" pos="0 0 -1.01498"/>
                  <site name="segment_4_centre" class="instrument"/>
                  <site name="joint_3" class="instrument" pos="-7.53237 0 0"/>
                  <site name="buoyancy+hydrodynamic_viscous_4_aft_site" class="spring_site" pos="-4.34882 0 0"/>
                  <site name="buoyancy+hydrodynamic_viscous_4_fwd_site" class="spring_site" pos="4.34882 0 0"/>
                  <body name="segment_3" pos="-15.0647 0 0">
                    <inertial pos="0.0573592 0 0" mass="3.92361e+06" diaginertia="1.40963e+08 7.41912e+07 7.41912e+07"/>
                    <joint name="bend_3" class="bend" stiffness="1.66583e+12" damping="4.16459e+09" pos="7.53237 0 0" axis="0 -1 0"/>
                    <geom name="segment_3_visual" class="visual" size="7.38172 15.941 7.4676" pos="0 0 -1.01498"/>
                    <site name="segment_3_centre" class="instrument"/>
                    <site name="joint_2" class="instrument" pos="-7.53237 0 0"/>
                    <site name="buoyancy+hydrodynamic_viscous_3_aft_site" class="spring_site" pos="-4.34882 0 0"/>
                    <site name="buoyancy+hydrodynamic_viscous_3_mid_site" class="spring_site" pos="0.00629332 0 0"/>
                    <site name="buoyancy+hydrodynamic_viscous_3_fwd_site" class="spring_site" pos="4.3614 0 0"/>
                    <body name="segment_2" pos="-15.0647 0 0">
                      <inertial pos="0.0601054 0 0" mass="3.74434e+06" diaginertia="1.3452e+08 7.08002e+07 7.08002e+07"/>
                      <joint name="bend_2" class="bend" stiffness="1.42955e+12" damping="3.57388e+09" pos="7.53237 0 0" axis="0 -1 0"/>
                      <geom name="segment_2_visual" class="visual" size="7.38172 15.941 7.4676" pos="0 0 -1.01498"/>
                      <site name="segment_2_centre" class="instrument"/>
                      <site name="joint_1" class="instrument" pos="-7.53237 0 0"/>
                      <site name="buoyancy+hydrodynamic_viscous_2_aft_site" class="spring_site" pos="-4.34882 0 0"/>
                      <site name="buoyancy+hydrodynamic_viscous_2_mid_site" class="spring_site" pos="0.00635706 0 0"/>
                      <site name="buoyancy+hydrodynamic_viscous_2_fwd_site" class="spring_site" pos="4.36153 0 0"/>
                      <body name="segment_1" pos="-15.0647 0 0">
                        <inertial pos="0.337551 0 0" mass="3.22159e+06" diaginertia="1.15065e+08 6.05604e+07 6.05604e+07"/>
                        <joint name="bend_1" class="bend" stiffness="1.18172e+12" damping="2.9543e+09" pos="7.53237 0 0" axis="0 -1 0"/>
                        <geom name="segment_1_visual" class="visual" size="7.38172 15.941 7.4676" pos="0 0 -1.01498"/>
                        <site name="segment_1_centre" class="instrument"/>
                        <site name="joint_0" class="instrument" pos="-7.53237 0 0"/>
                        <site name="buoyancy+hydrodynamic_viscous_1_aft_site" class="spring_site" pos="-4.34882 0 0"/>
                        <site name="buoyancy+hydrodynamic_viscous_1_mid_site" class="spring_site" pos="0.0426402 0 0"/>
                        <site name="buoyancy+hydrodynamic_viscous_1_fwd_site" class="spring_site" pos="4.4341 0 0"/>
                        <body name="segment_0" pos="-15.0647 0 0">
                          <inertial pos="0.46169 0 0" mass="2.35537e+06" diaginertia="8.36821e+07 4.40432e+07 4.40432e+07"/>
                          <joint name="bend_0" class="bend" stiffness="9.33489e+11" damping="2.33372e+09" pos="7.53237 0 0" axis="0 -1 0"/>
                          <geom name="segment_0_visual" class="visual" size="7.38172 15.941 7.4676" pos="0 0 -1.01498"/>
                          <site name="segment_0_centre" class="instrument"/>
                          <site name="buoyancy+hydrodynamic_viscous_0_aft_site" class="spring_site" pos="-4.34882 0 0"/>
                          <site name="buoyancy+hydrodynamic_viscous_0_mid_site" class="spring_site" pos="0.0457475 0 0"/>
                          <site name="buoyancy+hydrodynamic_viscous_0_fwd_site" class="spring_site" pos="4.44031 0 0"/>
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
    <general name="buoyancy+hydrodynamic_viscous_0_aft" site="buoyancy+hydrodynamic_viscous_0_aft_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="1.02337e+07 -2.01251e+06 -241561"/>
    <general name="buoyancy+hydrodynamic_viscous_0_mid" site="buoyancy+hydrodynamic_viscous_0_mid_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="444750 -87462.5 -10056.4"/>
    <general name="buoyancy+hydrodynamic_viscous_0_fwd" site="buoyancy+hydrodynamic_viscous_0_fwd_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="1.24199e+07 -2.05671e+06 -236480"/>
    <general name="buoyancy+hydrodynamic_viscous_1_aft" site="buoyancy+hydrodynamic_viscous_1_aft_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="1.44438e+07 -2.16557e+06 -241725"/>
    <general name="buoyancy+hydrodynamic_viscous_1_mid" site="buoyancy+hydrodynamic_viscous_1_mid_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="583773 -87525.7 -9386.63"/>
    <general name="buoyancy+hydrodynamic_viscous_1_fwd" site="buoyancy+hydrodynamic_viscous_1_fwd_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="1.65655e+07 -2.20978e+06 -236986"/>
    <general name="buoyancy+hydrodynamic_viscous_2_aft" site="buoyancy+hydrodynamic_viscous_2_aft_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="1.808e+07 -2.30957e+06 -243694"/>
    <general name="buoyancy+hydrodynamic_viscous_2_mid" site="buoyancy+hydrodynamic_viscous_2_mid_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="106183 -13564 -1422.83"/>
    <general name="buoyancy+hydrodynamic_viscous_2_fwd" site="buoyancy+hydrodynamic_viscous_2_fwd_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="1.85332e+07 -2.31637e+06 -242981"/>
    <general name="buoyancy+hydrodynamic_viscous_3_aft" site="buoyancy+hydrodynamic_viscous_3_aft_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="1.8958e+07 -2.3331e+06 -243697"/>
    <general name="buoyancy+hydrodynamic_viscous_3_mid" site="buoyancy+hydrodynamic_viscous_3_mid_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="110218 -13564.2 -1408.61"/>
    <general name="buoyancy+hydrodynamic_viscous_3_fwd" site="buoyancy+hydrodynamic_viscous_3_fwd_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="1.94092e+07 -2.33989e+06 -242992"/>
    <general name="buoyancy+hydrodynamic_viscous_4_aft" site="buoyancy+hydrodynamic_viscous_4_aft_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="1.96868e+07 -2.35504e+06 -244049"/>
    <general name="buoyancy+hydrodynamic_viscous_4_fwd" site="buoyancy+hydrodynamic_viscous_4_fwd_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="1.97103e+07 -2.35504e+06 -244049"/>
    <general name="buoyancy+hydrodynamic_viscous_5_aft" site="buoyancy+hydrodynamic_viscous_5_aft_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="1.97275e+07 -2.35504e+06 -244049"/>
    <general name="buoyancy+hydrodynamic_viscous_5_fwd" site="buoyancy+hydrodynamic_viscous_5_fwd_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="1.97509e+07 -2.35504e+06 -244049"/>
    <general name="buoyancy+hydrodynamic_viscous_6_aft" site="buoyancy+hydrodynamic_viscous_6_aft_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="1.97595e+07 -2.35504e+06 -244049"/>
    <general name="buoyancy+hydrodynamic_viscous_6_fwd" site="buoyancy+hydrodynamic_viscous_6_fwd_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="1.97595e+07 -2.35504e+06 -244049"/>
    <general name="buoyancy+hydrodynamic_viscous_7_aft" site="buoyancy+hydrodynamic_viscous_7_aft_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="1.97595e+07 -2.35504e+06 -244049"/>
    <general name="buoyancy+hydrodynamic_viscous_7_fwd" site="buoyancy+hydrodynamic_viscous_7_fwd_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="1.97595e+07 -2.35504e+06 -244049"/>
    <general name="buoyancy+hydrodynamic_viscous_8_aft" site="buoyancy+hydrodynamic_viscous_8_aft_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="1.97595e+07 -2.35504e+06 -244049"/>
    <general name="buoyancy+hydrodynamic_viscous_8_fwd" site="buoyancy+hydrodynamic_viscous_8_fwd_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="1.97595e+07 -2.35504e+06 -244049"/>
    <general name="buoyancy+hydrodynamic_viscous_9_aft" site="buoyancy+hydrodynamic_viscous_9_aft_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="1.97595e+07 -2.35504e+06 -244049"/>
    <general name="buoyancy+hydrodynamic_viscous_9_fwd" site="buoyancy+hydrodynamic_viscous_9_fwd_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="1.97595e+07 -2.35504e+06 -244049"/>
    <general name="buoyancy+hydrodynamic_viscous_10_aft" site="buoyancy+hydrodynamic_viscous_10_aft_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="1.97595e+07 -2.35504e+06 -244049"/>
    <general name="buoyancy+hydrodynamic_viscous_10_fwd" site="buoyancy+hydrodynamic_viscous_10_fwd_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="1.97595e+07 -2.35504e+06 -244049"/>
    <general name="buoyancy+hydrodynamic_viscous_11_aft" site="buoyancy+hydrodynamic_viscous_11_aft_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="1.97595e+07 -2.35504e+06 -244049"/>
    <general name="buoyancy+hydrodynamic_viscous_11_fwd" site="buoyancy+hydrodynamic_viscous_11_fwd_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="1.97595e+07 -2.35504e+06 -244049"/>
    <general name="buoyancy+hydrodynamic_viscous_12_aft" site="buoyancy+hydrodynamic_viscous_12_aft_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="1.97595e+07 -2.35504e+06 -244049"/>
    <general name="buoyancy+hydrodynamic_viscous_12_fwd" site="buoyancy+hydrodynamic_viscous_12_fwd_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="1.97595e+07 -2.35504e+06 -244049"/>
    <general name="buoyancy+hydrodynamic_viscous_13_aft" site="buoyancy+hydrodynamic_viscous_13_aft_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="1.97595e+07 -2.35504e+06 -244049"/>
    <general name="buoyancy+hydrodynamic_viscous_13_fwd" site="buoyancy+hydrodynamic_viscous_13_fwd_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="1.97595e+07 -2.35504e+06 -244049"/>
    <general name="buoyancy+hydrodynamic_viscous_14_aft" site="buoyancy+hydrodynamic_viscous_14_aft_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="1.97509e+07 -2.35504e+06 -244049"/>
    <general name="buoyancy+hydrodynamic_viscous_14_fwd" site="buoyancy+hydrodynamic_viscous_14_fwd_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="1.97275e+07 -2.35504e+06 -244049"/>
    <general name="buoyancy+hydrodynamic_viscous_15_aft" site="buoyancy+hydrodynamic_viscous_15_aft_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="1.97103e+07 -2.35504e+06 -244049"/>
    <general name="buoyancy+hydrodynamic_viscous_15_fwd" site="buoyancy+hydrodynamic_viscous_15_fwd_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="1.96868e+07 -2.35504e+06 -244049"/>
    <general name="buoyancy+hydrodynamic_viscous_16_aft" site="buoyancy+hydrodynamic_viscous_16_aft_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="1.94008e+07 -2.33229e+06 -242460"/>
    <general name="buoyancy+hydrodynamic_viscous_16_mid" site="buoyancy+hydrodynamic_viscous_16_mid_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="167254 -20363.8 -2116.98"/>
    <general name="buoyancy+hydrodynamic_viscous_16_fwd" site="buoyancy+hydrodynamic_viscous_16_fwd_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="1.9072e+07 -2.32209e+06 -243521"/>
    <general name="buoyancy+hydrodynamic_viscous_17_aft" site="buoyancy+hydrodynamic_viscous_17_aft_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="1.86871e+07 -2.29694e+06 -242436"/>
    <general name="buoyancy+hydrodynamic_viscous_17_mid" site="buoyancy+hydrodynamic_viscous_17_mid_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="163462 -20363.1 -2149.27"/>
    <general name="buoyancy+hydrodynamic_viscous_17_fwd" site="buoyancy+hydrodynamic_viscous_17_fwd_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="1.83564e+07 -2.28674e+06 -243513"/>
    <general name="buoyancy+hydrodynamic_viscous_18_aft" site="buoyancy+hydrodynamic_viscous_18_aft_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="1.60673e+07 -2.02216e+06 -224601"/>
    <general name="buoyancy+hydrodynamic_viscous_18_mid" site="buoyancy+hydrodynamic_viscous_18_mid_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="1.7999e+06 -231318 -25692.5"/>
    <general name="buoyancy+hydrodynamic_viscous_18_fwd" site="buoyancy+hydrodynamic_viscous_18_fwd_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="1.4808e+07 -1.90309e+06 -237804"/>
    <general name="buoyancy+hydrodynamic_viscous_19_aft" site="buoyancy+hydrodynamic_viscous_19_aft_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="1.23213e+07 -1.61084e+06 -220223"/>
    <general name="buoyancy+hydrodynamic_viscous_19_mid" site="buoyancy+hydrodynamic_viscous_19_mid_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="1.69797e+06 -229732 -31407.3"/>
    <general name="buoyancy+hydrodynamic_viscous_19_fwd" site="buoyancy+hydrodynamic_viscous_19_fwd_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="1.10254e+07 -1.49172e+06 -236467"/>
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
    <key name="rest" qpos="-3.854188720573573e-06 -1.0246017032207192e-08 -3.8704218275770904e-09 -3.5315588741556953e-09 -3.1118953714179586e-09 -2.5451014555636833e-09 -1.6998690127550685e-09 -7.662171531871892e-10 2.1063702511753398e-10 4.694032039638614e-10 1.434887298053962e-10 -4.091412265067321e-09 -4.188957690153711e-09 -4.166376428511755e-09 -4.024733559574871e-09 -3.799041361322305e-09 -3.5180022045778714e-09 -3.3444112783959842e-09 -2.8721171176301517e-09 -1.8420827967785995e-09 -8.012072060301995e-10"/>
  </keyframe>
</mujoco>
