<mujoco model="virtualrig_c6-s-85a-lines">
  <!-- virtualrig c6-s-85a-lines: 20 segments, written from the MjSpec at 6 significant digits; load key 'rest' for
       the rest state of this file. -->
  <!-- Radians everywhere: MuJoCo 4 reads angles as degrees unless told otherwise.  fusestatic: a body welded to
       its parent (a weight carrying added mass in air, an exciter's frame) is merged into it when the model is
       compiled, inertia combined, sites and geoms kept: fewer bodies for MuJoCo's kinematics, same dynamics. -->
  <compiler angle="radian"/>

  <option timestep="0.0016" gravity="0 0 -9.80665" integrator="RK4">
    <flag contact="disable"/>
  </option>

  <statistic extent="190.5" center="95.25 0 0"/>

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
      <site size="0.47625 0 0" group="2" rgba="1 0.8 0 1"/>
    </default>
    <default class="spring_site">
      <site size="0.47625 0 0" group="3" rgba="0.2 0.8 0.3 1"/>
    </default>
  </default>

  <asset>
    <material name="hull" rgba="0.55 0.25 0.2 1"/>
    <material name="weight" rgba="0.35 0.35 0.38 1"/>
  </asset>

  <worldbody>
    <site name="ground_reference" class="spring_site"/>
    <body name="segment_10" pos="100.012 0 0">
      <inertial pos="-0.0400663 0 0" mass="2.24552e+06" diaginertia="3.22498e+07 1.69736e+07 1.69736e+07"/>
      <joint name="root_heave" type="slide"/>
      <joint name="root_pitch" pos="-4.7625 0 0" axis="0 1 0"/>
      <geom name="segment_10_visual" class="visual" size="4.66725 13.716 8.0772" pos="0 0 -1.9812"/>
      <site name="segment_10_centre" class="instrument"/>
      <site name="joint_9" class="instrument" pos="-4.7625 0 0"/>
      <site name="buoyancy+hydrodynamic_viscous_10_aft_site" class="spring_site" pos="-2.7616 0 0"/>
      <site name="buoyancy+hydrodynamic_viscous_10_mid_site" class="spring_site" pos="-0.00598503 0 0"/>
      <site name="buoyancy+hydrodynamic_viscous_10_fwd_site" class="spring_site" pos="2.74963 0 0"/>
      <body name="segment_11" pos="9.525 0 0">
        <inertial pos="-0.0421962 0 0" mass="2.13217e+06" diaginertia="3.06212e+07 1.61164e+07 1.61164e+07"/>
        <joint name="bend_10" class="bend" stiffness="2.57718e+12" damping="1.92e+09" pos="-4.7625 0 0"/>
        <geom name="segment_11_visual" class="visual" size="4.66725 13.716 8.0772" pos="0 0 -1.9812"/>
        <site name="segment_11_centre" class="instrument"/>
        <site name="joint_10" class="instrument" pos="-4.7625 0 0"/>
        <site name="buoyancy+hydrodynamic_viscous_11_aft_site" class="spring_site" pos="-2.76178 0 0"/>
        <site name="buoyancy+hydrodynamic_viscous_11_mid_site" class="spring_site" pos="-0.00607666 0 0"/>
        <site name="buoyancy+hydrodynamic_viscous_11_fwd_site" class="spring_site" pos="2.74963 0 0"/>
        <body name="segment_12" pos="9.525 0 0">
          <inertial pos="-0.101544 0 0" mass="1.95072e+06" diaginertia="2.79837e+07 1.47282e+07 1.47282e+07"/>
          <joint name="bend_11" class="bend" stiffness="2.56908e+12" damping="1.91396e+09" pos="-4.7625 0 0"/>
          <geom name="segment_12_visual" class="visual" size="4.66725 13.716 8.0772" pos="0 0 -1.9812"/>
          <site name="segment_12_centre" class="instrument"/>
          <site name="joint_11" class="instrument" pos="-4.7625 0 0"/>
          <site name="buoyancy+hydrodynamic_viscous_12_aft_site" class="spring_site" pos="-2.79556 0 0"/>
          <site name="buoyancy+hydrodynamic_viscous_12_mid_site" class="spring_site" pos="-0.0229647 0 0"/>
          <site name="buoyancy+hydrodynamic_viscous_12_fwd_site" class="spring_site" pos="2.74963 0 0"/>
          <body name="segment_13" pos="9.525 0 0">
            <inertial pos="-0.11644 0 0" mass="1.70116e+06" diaginertia="2.43932e+07 1.28385e+07 1.28385e+07"/>
            <joint name="bend_12" class="bend" stiffness="2.51256e+12" damping="1.87186e+09" pos="-4.7625 0 0"/>
            <geom name="segment_13_visual" class="visual" size="4.66725 13.716 8.0772" pos="0 0 -1.9812"/>
            <site name="segment_13_centre" class="instrument"/>
            <site name="joint_12" class="instrument" pos="-4.7625 0 0"/>
            <site name="buoyancy+hydrodynamic_viscous_13_aft_site" class="spring_site" pos="-2.79838 0 0"/>
            <site name="buoyancy+hydrodynamic_viscous_13_mid_site" class="spring_site" pos="-0.0243751 0 0"/>
            <site name="buoyancy+hydrodynamic_viscous_13_fwd_site" class="spring_site" pos="2.74963 0 0"/>
            <body name="segment_14" pos="9.525 0 0">
              <inertial pos="-0.112201 0 0" mass="1.47233e+06" diaginertia="2.11146e+07 1.11129e+07 1.11129e+07"/>
              <joint name="bend_13" class="bend" stiffness="2.43152e+12" damping="1.81148e+09" pos="-4.7625 0 0"/>
              <geom name="segment_14_visual" class="visual" size="4.66725 13.716 8.0772" pos="0 0 -1.9812"/>
              <site name="segment_14_centre" class="instrument"/>
              <site name="joint_13" class="instrument" pos="-4.7625 0 0"/>
              <site name="buoyancy+hydrodynamic_viscous_14_aft_site" class="spring_site" pos="-2.83589 0 0"/>
              <site name="buoyancy+hydrodynamic_viscous_14_mid_site" class="spring_site" pos="-0.043128 0 0"/>
              <site name="buoyancy+hydrodynamic_viscous_14_fwd_site" class="spring_site" pos="2.74963 0 0"/>
              <body name="segment_15" pos="9.525 0 0">
                <inertial pos="-0.130672 0 0" mass="1.26421e+06" diaginertia="1.81192e+07 9.5364e+06 9.5364e+06"/>
                <joint name="bend_14" class="bend" stiffness="2.2536e+12" damping="1.67893e+09" pos="-4.7625 0 0"/>
                <geom name="segment_15_visual" class="visual" size="4.66725 13.716 8.0772" pos="0 0 -1.9812"/>
                <site name="segment_15_centre" class="instrument"/>
                <site name="joint_14" class="instrument" pos="-4.7625 0 0"/>
                <site name="buoyancy+hydrodynamic_viscous_15_aft_site" class="spring_site" pos="-2.8464 0 0"/>
                <site name="buoyancy+hydrodynamic_viscous_15_mid_site" class="spring_site" pos="-0.0483842 0 0"/>
                <site name="buoyancy+hydrodynamic_viscous_15_fwd_site" class="spring_site" pos="2.74963 0 0"/>
                <body name="segment_16" pos="9.525 0 0">
                  <inertial pos="-0.133911 0 0" mass="1.0699e+06" diaginertia="1.53325e+07 8.06973e+06 8.06973e+06"/>
                  <joint name="bend_15" class="bend" stiffness="2.04285e+12" damping="1.52192e+09" pos="-4.7625 0 0"/>
                  <geom name="segment_16_visual" class="visual" size="4.66725 13.716 8.0772" pos="0 0 -1.9812"/>
                  <site name="segment_16_centre" class="instrument"/>
                  <site name="joint_15" class="instrument" pos="-4.7625 0 0"/>
                  <site name="buoyancy+hydrodynamic_viscous_16_aft_site" class="spring_site" pos="-2.92576 0 0"/>
                  <site name="buoyancy+hydrodynamic_viscous_16_mid_site" class="spring_site" pos="-0.0880654 0 0"/>
                  <site name="buoyancy+hydrodynamic_viscous_16_fwd_site" class="spring_site" pos="2.74963 0 0"/>
                  <body name="segment_17" pos="9.525 0 0">
                    <inertial pos="-0.161088 0 0" mass="889397" diaginertia="1.27322e+07 6.70118e+06 6.70118e+06"/>
                    <joint name="bend_16" class="bend" stiffness="1.73466e+12" damping="1.29232e+09" pos="-4.7625 0 0"/>
                    <geom name="segment_17_visual" class="visual" size="4.66725 13.716 8.0772" pos="0 0 -1.9812"/>
                    <site name="segment_17_centre" class="instrument"/>
                    <site name="joint_16" class="instrument" pos="-4.7625 0 0"/>
                    <site name="buoyancy+hydrodynamic_viscous_17_aft_site" class="spring_site" pos="-2.97588 0 0"/>
                    <site name="buoyancy+hydrodynamic_viscous_17_mid_site" class="spring_site" pos="-0.113126 0 0"/>
                    <site name="buoyancy+hydrodynamic_viscous_17_fwd_site" class="spring_site" pos="2.74963 0 0"/>
                    <body name="segment_18" pos="9.525 0 0">
                      <inertial pos="-0.305093 0 0" mass="670322" diaginertia="9.51055e+06 5.00555e+06 5.00555e+06"/>
                      <joint name="bend_17" class="bend" stiffness="1.41141e+12" damping="1.0515e+09" pos="-4.7625 0 0"/>
                      <geom name="segment_18_visual" class="visual" size="4.66725 13.716 8.0772" pos="0 0 -1.9812"/>
                      <site name="segment_18_centre" class="instrument"/>
                      <site name="joint_17" class="instrument" pos="-4.7625 0 0"/>
                      <site name="buoyancy+hydrodynamic_viscous_18_aft_site" class="spring_site" pos="-3.2274 0 0"/>
                      <site name="buoyancy+hydrodynamic_viscous_18_mid_site" class="spring_site" pos="-0.238884 0 0"/>
                      <site name="buoyancy+hydrodynamic_viscous_18_fwd_site" class="spring_site" pos="2.74963 0 0"/>
                      <body name="segment_19" pos="9.525 0 0">
                        <inertial pos="-0.495578 0 0" mass="412671" diaginertia="5.7354e+06 3.01863e+06 3.01863e+06"/>
                        <joint name="bend_18" class="bend" stiffness="1.0874e+12" damping="8.10115e+08" pos="-4.7625 0 0"/>
                        <geom name="segment_19_visual" class="visual" size="4.66725 13.716 8.0772" pos="0 0 -1.9812"/>
                        <site name="segment_19_centre" class="instrument"/>
                        <site name="joint_18" class="instrument" pos="-4.7625 0 0"/>
                        <site name="buoyancy+hydrodynamic_viscous_19_aft_site" class="spring_site" pos="-3.83256 0 0"/>
                        <site name="buoyancy+hydrodynamic_viscous_19_mid_site" class="spring_site" pos="-0.541467 0 0"/>
                        <site name="buoyancy+hydrodynamic_viscous_19_fwd_site" class="spring_site" pos="2.74963 0 0"/>
                      </body>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
      <body name="segment_9" pos="-9.525 0 0">
        <inertial pos="0 0 0" mass="2.30219e+06" diaginertia="3.30707e+07 1.74057e+07 1.74057e+07"/>
        <joint name="bend_9" class="bend" stiffness="2.57718e+12" damping="1.92e+09" pos="4.7625 0 0" axis="0 -1 0"/>
        <geom name="segment_9_visual" class="visual" size="4.66725 13.716 8.0772" pos="0 0 -1.9812"/>
        <site name="segment_9_centre" class="instrument"/>
        <site name="joint_8" class="instrument" pos="-4.7625 0 0"/>
        <site name="buoyancy+hydrodynamic_viscous_9_aft_site" class="spring_site" pos="-2.74963 0 0"/>
        <site name="buoyancy+hydrodynamic_viscous_9_fwd_site" class="spring_site" pos="2.74963 0 0"/>
        <body name="segment_8" pos="-9.525 0 0">
          <inertial pos="0 0 0" mass="2.30219e+06" diaginertia="3.30707e+07 1.74057e+07 1.74057e+07"/>
          <joint name="bend_8" class="bend" stiffness="2.57718e+12" damping="1.92e+09" pos="4.7625 0 0" axis="0 -1 0"/>
          <geom name="segment_8_visual" class="visual" size="4.66725 13.716 8.0772" pos="0 0 -1.9812"/>
          <site name="segment_8_centre" class="instrument"/>
          <site name="joint_7" class="instrument" pos="-4.7625 0 0"/>
          <site name="buoyancy+hydrodynamic_viscous_8_aft_site" class="spring_site" pos="-2.74963 0 0"/>
          <site name="buoyancy+hydrodynamic_viscous_8_fwd_site" class="spring_site" pos="2.74963 0 0"/>
          <body name="segment_7" pos="-9.525 0 0">
            <inertial pos="0.0489165 0 0" mass="2.23337e+06" diaginertia="3.2072e+07 1.688e+07 1.688e+07"/>
            <joint name="bend_7" class="bend" stiffness="2.57718e+12" damping="1.92e+09" pos="4.7625 0 0" axis="0 -1 0"/>
            <geom name="segment_7_visual" class="visual" size="4.66725 13.716 8.0772" pos="0 0 -1.9812"/>
            <site name="segment_7_centre" class="instrument"/>
            <site name="joint_6" class="instrument" pos="-4.7625 0 0"/>
            <site name="buoyancy+hydrodynamic_viscous_7_aft_site" class="spring_site" pos="-2.74963 0 0"/>
            <site name="buoyancy+hydrodynamic_viscous_7_mid_site" class="spring_site" pos="0.00198791 0 0"/>
            <site name="buoyancy+hydrodynamic_viscous_7_fwd_site" class="spring_site" pos="2.75361 0 0"/>
            <body name="segment_6" pos="-9.525 0 0">
              <inertial pos="0.052129 0 0" mass="2.09574e+06" diaginertia="3.00942e+07 1.58391e+07 1.58391e+07"/>
              <joint name="bend_6" class="bend" stiffness="2.57718e+12" damping="1.92e+09" pos="4.7625 0 0" axis="0 -1 0"/>
              <geom name="segment_6_visual" class="visual" size="4.66725 13.716 8.0772" pos="0 0 -1.9812"/>
              <site name="segment_6_centre" class="instrument"/>
              <site name="joint_5" class="instrument" pos="-4.7625 0 0"/>
              <site name="buoyancy+hydrodynamic_viscous_6_aft_site" class="spring_site" pos="-2.74963 0 0"/>
              <site name="buoyancy+hydrodynamic_viscous_6_mid_site" class="spring_site" pos="0.00199792 0 0"/>
              <site name="buoyancy+hydrodynamic_viscous_6_fwd_site" class="spring_site" pos="2.75363 0 0"/>
              <body name="segment_5" pos="-9.525 0 0">
                <inertial pos="0.0965479 0 0" mass="1.91071e+06" diaginertia="2.74134e+07 1.44281e+07 1.44281e+07"/>
                <joint name="bend_5" class="bend" stiffness="2.55264e+12" damping="1.90171e+09" pos="4.7625 0 0" axis="0 -1 0"/>
                <geom name="segment_5_visual" class="visual" size="4.66725 13.716 8.0772" pos="0 0 -1.9812"/>
                <site name="segment_5_centre" class="instrument"/>
                <site name="joint_4" class="instrument" pos="-4.7625 0 0"/>
                <site name="buoyancy+hydrodynamic_viscous_5_aft_site" class="spring_site" pos="-2.74963 0 0"/>
                <site name="buoyancy+hydrodynamic_viscous_5_mid_site" class="spring_site" pos="0.0121573 0 0"/>
                <site name="buoyancy+hydrodynamic_viscous_5_fwd_site" class="spring_site" pos="2.77395 0 0"/>
                <body name="segment_4" pos="-9.525 0 0">
                  <inertial pos="0.109918 0 0" mass="1.6783e+06" diaginertia="2.40701e+07 1.26685e+07 1.26685e+07"/>
                  <joint name="bend_4" class="bend" stiffness="2.38263e+12" damping="1.77506e+09" pos="4.7625 0 0" axis="0 -1 0"/>
                  <geom name="segment_4_visual" class="visual" size="4.66725 13.716 8.0772" pos="0 0 -1.9812"/>
                  <site name="segment_4_centre" class="instrument"/>
                  <site name="joint_3" class="instrument" pos="-4.7625 0 0"/>
                  <site name="buoyancy+hydrodynamic_viscous_4_aft_site" class="spring_site" pos="-2.74963 0 0"/>
                  <site name="buoyancy+hydrodynamic_viscous_4_mid_site" class="spring_site" pos="0.0125415 0 0"/>
                  <site name="buoyancy+hydrodynamic_viscous_4_fwd_site" class="spring_site" pos="2.77471 0 0"/>
                  <body name="segment_3" pos="-9.525 0 0">
                    <inertial pos="0.139245 0 0" mass="1.43613e+06" diaginertia="2.0577e+07 1.083e+07 1.083e+07"/>
                    <joint name="bend_3" class="bend" stiffness="2.17196e+12" damping="1.61811e+09" pos="4.7625 0 0" axis="0 -1 0"/>
                    <geom name="segment_3_visual" class="visual" size="4.66725 13.716 8.0772" pos="0 0 -1.9812"/>
                    <site name="segment_3_centre" class="instrument"/>
                    <site name="joint_2" class="instrument" pos="-4.7625 0 0"/>
                    <site name="buoyancy+hydrodynamic_viscous_3_aft_site" class="spring_site" pos="-2.74963 0 0"/>
                    <site name="buoyancy+hydrodynamic_viscous_3_mid_site" class="spring_site" pos="0.0284425 0 0"/>
                    <site name="buoyancy+hydrodynamic_viscous_3_fwd_site" class="spring_site" pos="2.80652 0 0"/>
                    <body name="segment_2" pos="-9.525 0 0">
                      <inertial pos="0.168869 0 0" mass="1.1842e+06" diaginertia="1.69467e+07 8.9193e+06 8.9193e+06"/>
                      <joint name="bend_2" class="bend" stiffness="1.86386e+12" damping="1.38858e+09" pos="4.7625 0 0" axis="0 -1 0"/>
                      <geom name="segment_2_visual" class="visual" size="4.66725 13.716 8.0772" pos="0 0 -1.9812"/>
                      <site name="segment_2_centre" class="instrument"/>
                      <site name="joint_1" class="instrument" pos="-4.7625 0 0"/>
                      <site name="buoyancy+hydrodynamic_viscous_2_aft_site" class="spring_site" pos="-2.74963 0 0"/>
                      <site name="buoyancy+hydrodynamic_viscous_2_mid_site" class="spring_site" pos="0.030638 0 0"/>
                      <site name="buoyancy+hydrodynamic_viscous_2_fwd_site" class="spring_site" pos="2.81091 0 0"/>
                      <body name="segment_1" pos="-9.525 0 0">
                        <inertial pos="0.254497 0 0" mass="912019" diaginertia="1.29888e+07 6.83622e+06 6.83622e+06"/>
                        <joint name="bend_1" class="bend" stiffness="1.5407e+12" damping="1.14782e+09" pos="4.7625 0 0" axis="0 -1 0"/>
                        <geom name="segment_1_visual" class="visual" size="4.66725 13.716 8.0772" pos="0 0 -1.9812"/>
                        <site name="segment_1_centre" class="instrument"/>
                        <site name="joint_0" class="instrument" pos="-4.7625 0 0"/>
                        <site name="buoyancy+hydrodynamic_viscous_1_aft_site" class="spring_site" pos="-2.74963 0 0"/>
                        <site name="buoyancy+hydrodynamic_viscous_1_mid_site" class="spring_site" pos="0.0656203 0 0"/>
                        <site name="buoyancy+hydrodynamic_viscous_1_fwd_site" class="spring_site" pos="2.88087 0 0"/>
                        <body name="segment_0" pos="-9.525 0 0">
                          <inertial pos="0.374606 0 0" mass="619601" diaginertia="8.7353e+06 4.59753e+06 4.59753e+06"/>
                          <joint name="bend_0" class="bend" stiffness="1.21701e+12" damping="9.06674e+08" pos="4.7625 0 0" axis="0 -1 0"/>
                          <geom name="segment_0_visual" class="visual" size="4.66725 13.716 8.0772" pos="0 0 -1.9812"/>
                          <site name="segment_0_centre" class="instrument"/>
                          <site name="buoyancy+hydrodynamic_viscous_0_aft_site" class="spring_site" pos="-2.74963 0 0"/>
                          <site name="buoyancy+hydrodynamic_viscous_0_mid_site" class="spring_site" pos="0.078607 0 0"/>
                          <site name="buoyancy+hydrodynamic_viscous_0_fwd_site" class="spring_site" pos="2.90684 0 0"/>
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
    <general name="buoyancy+hydrodynamic_viscous_0_aft" site="buoyancy+hydrodynamic_viscous_0_aft_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="2.55975e+06 -734603 -158602"/>
    <general name="buoyancy+hydrodynamic_viscous_0_mid" site="buoyancy+hydrodynamic_viscous_0_mid_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="320784 -92059.2 -17604.5"/>
    <general name="buoyancy+hydrodynamic_viscous_0_fwd" site="buoyancy+hydrodynamic_viscous_0_fwd_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="3.19568e+06 -782031 -149548"/>
    <general name="buoyancy+hydrodynamic_viscous_1_aft" site="buoyancy+hydrodynamic_viscous_1_aft_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="3.96766e+06 -898537 -159258"/>
    <general name="buoyancy+hydrodynamic_viscous_1_mid" site="buoyancy+hydrodynamic_viscous_1_mid_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="408490 -92508.9 -14832"/>
    <general name="buoyancy+hydrodynamic_viscous_1_fwd" site="buoyancy+hydrodynamic_viscous_1_fwd_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="4.5677e+06 -945952 -151665"/>
    <general name="buoyancy+hydrodynamic_viscous_2_aft" site="buoyancy+hydrodynamic_viscous_2_aft_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="5.39342e+06 -1.05657e+06 -161122"/>
    <general name="buoyancy+hydrodynamic_viscous_2_mid" site="buoyancy+hydrodynamic_viscous_2_mid_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="248765 -48732.9 -7100.39"/>
    <general name="buoyancy+hydrodynamic_viscous_2_fwd" site="buoyancy+hydrodynamic_viscous_2_fwd_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="5.9708e+06 -1.08121e+06 -157532"/>
    <general name="buoyancy+hydrodynamic_viscous_3_aft" site="buoyancy+hydrodynamic_viscous_3_aft_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="6.61959e+06 -1.14191e+06 -161244"/>
    <general name="buoyancy+hydrodynamic_viscous_3_mid" site="buoyancy+hydrodynamic_viscous_3_mid_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="282731 -48772.3 -6602.01"/>
    <general name="buoyancy+hydrodynamic_viscous_3_fwd" site="buoyancy+hydrodynamic_viscous_3_fwd_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="7.18132e+06 -1.16655e+06 -157909"/>
    <general name="buoyancy+hydrodynamic_viscous_4_aft" site="buoyancy+hydrodynamic_viscous_4_aft_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="7.86641e+06 -1.22398e+06 -162145"/>
    <general name="buoyancy+hydrodynamic_viscous_4_mid" site="buoyancy+hydrodynamic_viscous_4_mid_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="145517 -22641.9 -2944.71"/>
    <general name="buoyancy+hydrodynamic_viscous_4_fwd" site="buoyancy+hydrodynamic_viscous_4_fwd_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="8.44663e+06 -1.23536e+06 -160666"/>
    <general name="buoyancy+hydrodynamic_viscous_5_aft" site="buoyancy+hydrodynamic_viscous_5_aft_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="9.0019e+06 -1.26338e+06 -162167"/>
    <general name="buoyancy+hydrodynamic_viscous_5_mid" site="buoyancy+hydrodynamic_viscous_5_mid_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="161352 -22645 -2855.3"/>
    <general name="buoyancy+hydrodynamic_viscous_5_fwd" site="buoyancy+hydrodynamic_viscous_5_fwd_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="9.57446e+06 -1.27475e+06 -160733"/>
    <general name="buoyancy+hydrodynamic_viscous_6_aft" site="buoyancy+hydrodynamic_viscous_6_aft_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="1.00742e+07 -1.30053e+06 -162759"/>
    <general name="buoyancy+hydrodynamic_viscous_6_mid" site="buoyancy+hydrodynamic_viscous_6_mid_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="29344.2 -3788.18 -472.708"/>
    <general name="buoyancy+hydrodynamic_viscous_6_fwd" site="buoyancy+hydrodynamic_viscous_6_fwd_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="1.04486e+07 -1.30242e+06 -162523"/>
    <general name="buoyancy+hydrodynamic_viscous_7_aft" site="buoyancy+hydrodynamic_viscous_7_aft_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="1.07486e+07 -1.30709e+06 -162760"/>
    <general name="buoyancy+hydrodynamic_viscous_7_mid" site="buoyancy+hydrodynamic_viscous_7_mid_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="31151.4 -3788.19 -470.344"/>
    <general name="buoyancy+hydrodynamic_viscous_7_fwd" site="buoyancy+hydrodynamic_viscous_7_fwd_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="1.11222e+07 -1.30899e+06 -162525"/>
    <general name="buoyancy+hydrodynamic_viscous_8_aft" site="buoyancy+hydrodynamic_viscous_8_aft_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="1.12884e+07 -1.31322e+06 -162878"/>
    <general name="buoyancy+hydrodynamic_viscous_8_fwd" site="buoyancy+hydrodynamic_viscous_8_fwd_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="1.12884e+07 -1.31322e+06 -162878"/>
    <general name="buoyancy+hydrodynamic_viscous_9_aft" site="buoyancy+hydrodynamic_viscous_9_aft_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="1.12884e+07 -1.31322e+06 -162877"/>
    <general name="buoyancy+hydrodynamic_viscous_9_fwd" site="buoyancy+hydrodynamic_viscous_9_fwd_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="1.12884e+07 -1.31322e+06 -162877"/>
    <general name="buoyancy+hydrodynamic_viscous_10_aft" site="buoyancy+hydrodynamic_viscous_10_aft_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="1.10992e+07 -1.30054e+06 -161818"/>
    <general name="buoyancy+hydrodynamic_viscous_10_mid" site="buoyancy+hydrodynamic_viscous_10_mid_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="94886.6 -11348.1 -1411.97"/>
    <general name="buoyancy+hydrodynamic_viscous_10_fwd" site="buoyancy+hydrodynamic_viscous_10_fwd_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="1.08269e+07 -1.29485e+06 -162525"/>
    <general name="buoyancy+hydrodynamic_viscous_11_aft" site="buoyancy+hydrodynamic_viscous_11_aft_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="1.05461e+07 -1.28084e+06 -161802"/>
    <general name="buoyancy+hydrodynamic_viscous_11_mid" site="buoyancy+hydrodynamic_viscous_11_mid_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="91411.1 -11347.7 -1433.49"/>
    <general name="buoyancy+hydrodynamic_viscous_11_fwd" site="buoyancy+hydrodynamic_viscous_11_fwd_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="1.0272e+07 -1.27515e+06 -162520"/>
    <general name="buoyancy+hydrodynamic_viscous_12_aft" site="buoyancy+hydrodynamic_viscous_12_aft_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="9.67953e+06 -1.22746e+06 -158853"/>
    <general name="buoyancy+hydrodynamic_viscous_12_mid" site="buoyancy+hydrodynamic_viscous_12_mid_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="313149 -41352 -5351.6"/>
    <general name="buoyancy+hydrodynamic_viscous_12_fwd" site="buoyancy+hydrodynamic_viscous_12_fwd_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="9.13735e+06 -1.20661e+06 -161551"/>
    <general name="buoyancy+hydrodynamic_viscous_13_aft" site="buoyancy+hydrodynamic_viscous_13_aft_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="8.47392e+06 -1.15524e+06 -158609"/>
    <general name="buoyancy+hydrodynamic_viscous_13_mid" site="buoyancy+hydrodynamic_viscous_13_mid_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="288567 -41330.6 -5674.48"/>
    <general name="buoyancy+hydrodynamic_viscous_13_fwd" site="buoyancy+hydrodynamic_viscous_13_fwd_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="7.92024e+06 -1.13439e+06 -161471"/>
    <general name="buoyancy+hydrodynamic_viscous_14_aft" site="buoyancy+hydrodynamic_viscous_14_aft_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="7.17335e+06 -1.05375e+06 -155409"/>
    <general name="buoyancy+hydrodynamic_viscous_14_mid" site="buoyancy+hydrodynamic_viscous_14_mid_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="449007 -67166 -9905.75"/>
    <general name="buoyancy+hydrodynamic_viscous_14_fwd" site="buoyancy+hydrodynamic_viscous_14_fwd_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="6.81624e+06 -1.01963e+06 -160440"/>
    <general name="buoyancy+hydrodynamic_viscous_15_aft" site="buoyancy+hydrodynamic_viscous_15_aft_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="6.16544e+06 -935630 -154525"/>
    <general name="buoyancy+hydrodynamic_viscous_15_mid" site="buoyancy+hydrodynamic_viscous_15_mid_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="431348 -67035.3 -11071.3"/>
    <general name="buoyancy+hydrodynamic_viscous_15_fwd" site="buoyancy+hydrodynamic_viscous_15_fwd_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="5.80083e+06 -901501 -160158"/>
    <general name="buoyancy+hydrodynamic_viscous_16_aft" site="buoyancy+hydrodynamic_viscous_16_aft_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="4.98847e+06 -776260 -148027"/>
    <general name="buoyancy+hydrodynamic_viscous_16_mid" site="buoyancy+hydrodynamic_viscous_16_mid_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="684657 -102739 -19591.6"/>
    <general name="buoyancy+hydrodynamic_viscous_16_fwd" site="buoyancy+hydrodynamic_viscous_16_fwd_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="4.81896e+06 -723128 -158136"/>
    <general name="buoyancy+hydrodynamic_viscous_17_aft" site="buoyancy+hydrodynamic_viscous_17_aft_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="4.06467e+06 -592917 -144077"/>
    <general name="buoyancy+hydrodynamic_viscous_17_mid" site="buoyancy+hydrodynamic_viscous_17_mid_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="738794 -101763 -24728"/>
    <general name="buoyancy+hydrodynamic_viscous_17_fwd" site="buoyancy+hydrodynamic_viscous_17_fwd_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="3.91854e+06 -539746 -156950"/>
    <general name="buoyancy+hydrodynamic_viscous_18_aft" site="buoyancy+hydrodynamic_viscous_18_aft_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="2.73526e+06 -363133 -125901"/>
    <general name="buoyancy+hydrodynamic_viscous_18_mid" site="buoyancy+hydrodynamic_viscous_18_mid_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="1.24874e+06 -138200 -47915"/>
    <general name="buoyancy+hydrodynamic_viscous_18_fwd" site="buoyancy+hydrodynamic_viscous_18_fwd_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="2.58962e+06 -286598 -151939"/>
    <general name="buoyancy+hydrodynamic_viscous_19_aft" site="buoyancy+hydrodynamic_viscous_19_aft_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="691050 -116115 -91303.1"/>
    <general name="buoyancy+hydrodynamic_viscous_19_mid" site="buoyancy+hydrodynamic_viscous_19_mid_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="2.60839e+06 -113891 -89554.2"/>
    <general name="buoyancy+hydrodynamic_viscous_19_fwd" site="buoyancy+hydrodynamic_viscous_19_fwd_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="747476 -32637.3 -144898"/>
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
    <key name="rest" qpos="2.091414589585216e-06 7.207226161926409e-08 1.2088294292858768e-09 1.0970808650470764e-09 8.987827079444119e-10 6.086774618381891e-10 2.6207017014794305e-10 2.252514392859808e-11 -3.421470805305918e-11 1.3812655959436852e-11 1.4837085789356032e-11 1.2089391549692943e-09 1.3133660606772312e-09 1.3395277420011074e-09 1.1225498676440799e-09 1.008551532376387e-09 9.432420363892858e-10 7.55123750718465e-10 3.92631532835969e-10 1.1296423103727684e-10 3.1601838631798556e-11"/>
  </keyframe>
</mujoco>
