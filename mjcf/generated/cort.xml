<mujoco model="virtualrig_cort">
  <!-- virtualrig cort: 20 segments, written from the MjSpec at 6 significant digits; load key 'rest' for the rest
       state of this file. -->
  <!-- Radians everywhere: MuJoCo 4 reads angles as degrees unless told otherwise.  fusestatic: a body welded to
       its parent (a weight carrying added mass in air, an exciter's frame) is merged into it when the model is
       compiled, inertia combined, sites and geoms kept: fewer bodies for MuJoCo's kinematics, same dynamics. -->
  <compiler angle="radian"/>

  <option timestep="0.008" gravity="0 0 -9.80665" integrator="RK4">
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
      <inertial pos="0 0 0" mass="1.00498e+07" diaginertia="3.61121e+08 1.90063e+08 1.90063e+08"/>
      <joint name="root_heave" type="slide"/>
      <joint name="root_pitch" pos="-7.53237 0 0" axis="0 1 0"/>
      <geom name="segment_10_visual" class="visual" size="7.38172 15.941 7.4676" pos="0 0 -1.01498"/>
      <site name="segment_10_centre" class="instrument"/>
      <site name="joint_9" class="instrument" pos="-7.53237 0 0"/>
      <site name="buoyancy+hydrodynamic_viscous_10_aft_site" class="spring_site" pos="-4.34882 0 0"/>
      <site name="buoyancy+hydrodynamic_viscous_10_fwd_site" class="spring_site" pos="4.34882 0 0"/>
      <body name="segment_11" pos="15.0647 0 0">
        <inertial pos="-2.84217e-14 0 0" mass="1.00498e+07" diaginertia="3.61121e+08 1.90063e+08 1.90063e+08"/>
        <joint name="bend_10" class="bend" stiffness="1.9767e+12" damping="4.60571e+09" pos="-7.53237 0 0"/>
        <geom name="segment_11_visual" class="visual" size="7.38172 15.941 7.4676" pos="0 0 -1.01498"/>
        <site name="segment_11_centre" class="instrument"/>
        <site name="joint_10" class="instrument" pos="-7.53237 0 0"/>
        <site name="buoyancy+hydrodynamic_viscous_11_aft_site" class="spring_site" pos="-4.34882 0 0"/>
        <site name="buoyancy+hydrodynamic_viscous_11_fwd_site" class="spring_site" pos="4.34882 0 0"/>
        <body name="segment_12" pos="15.0647 0 0">
          <inertial pos="-2.84217e-14 0 0" mass="1.00498e+07" diaginertia="3.61121e+08 1.90063e+08 1.90063e+08"/>
          <joint name="bend_11" class="bend" stiffness="1.9767e+12" damping="4.60571e+09" pos="-7.53237 0 0"/>
          <geom name="segment_12_visual" class="visual" size="7.38172 15.941 7.4676" pos="0 0 -1.01498"/>
          <site name="segment_12_centre" class="instrument"/>
          <site name="joint_11" class="instrument" pos="-7.53237 0 0"/>
          <site name="buoyancy+hydrodynamic_viscous_12_aft_site" class="spring_site" pos="-4.34882 0 0"/>
          <site name="buoyancy+hydrodynamic_viscous_12_fwd_site" class="spring_site" pos="4.34882 0 0"/>
          <body name="segment_13" pos="15.0647 0 0">
            <inertial pos="0 0 0" mass="1.00498e+07" diaginertia="3.61121e+08 1.90063e+08 1.90063e+08"/>
            <joint name="bend_12" class="bend" stiffness="1.9767e+12" damping="4.60571e+09" pos="-7.53237 0 0"/>
            <geom name="segment_13_visual" class="visual" size="7.38172 15.941 7.4676" pos="0 0 -1.01498"/>
            <site name="segment_13_centre" class="instrument"/>
            <site name="joint_12" class="instrument" pos="-7.53237 0 0"/>
            <site name="buoyancy+hydrodynamic_viscous_13_aft_site" class="spring_site" pos="-4.34882 0 0"/>
            <site name="buoyancy+hydrodynamic_viscous_13_fwd_site" class="spring_site" pos="4.34882 0 0"/>
            <body name="segment_14" pos="15.0647 0 0">
              <inertial pos="2.84217e-14 0 0" mass="1.00498e+07" diaginertia="3.61121e+08 1.90063e+08 1.90063e+08"/>
              <joint name="bend_13" class="bend" stiffness="1.9767e+12" damping="4.60571e+09" pos="-7.53237 0 0"/>
              <geom name="segment_14_visual" class="visual" size="7.38172 15.941 7.4676" pos="0 0 -1.01498"/>
              <site name="segment_14_centre" class="instrument"/>
              <site name="joint_13" class="instrument" pos="-7.53237 0 0"/>
              <site name="buoyancy+hydrodynamic_viscous_14_aft_site" class="spring_site" pos="-4.34882 0 0"/>
              <site name="buoyancy+hydrodynamic_viscous_14_fwd_site" class="spring_site" pos="4.34882 0 0"/>
              <body name="segment_15" pos="15.0647 0 0">
                <inertial pos="0 0 0" mass="1.00498e+07" diaginertia="3.61121e+08 1.90063e+08 1.90063e+08"/>
                <joint name="bend_14" class="bend" stiffness="1.9767e+12" damping="4.60571e+09" pos="-7.53237 0 0"/>
                <geom name="segment_15_visual" class="visual" size="7.38172 15.941 7.4676" pos="0 0 -1.01498"/>
                <site name="segment_15_centre" class="instrument"/>
                <site name="joint_14" class="instrument" pos="-7.53237 0 0"/>
                <site name="buoyancy+hydrodynamic_viscous_15_aft_site" class="spring_site" pos="-4.34882 0 0"/>
                <site name="buoyancy+hydrodynamic_viscous_15_fwd_site" class="spring_site" pos="4.34882 0 0"/>
                <body name="segment_16" pos="15.0647 0 0">
                  <inertial pos="-2.84217e-14 0 0" mass="1.00498e+07" diaginertia="3.61121e+08 1.90063e+08 1.90063e+08"/>
                  <joint name="bend_15" class="bend" stiffness="1.9767e+12" damping="4.60571e+09" pos="-7.53237 0 0"/>
                  <geom name="segment_16_visual" class="visual" size="7.38172 15.941 7.4676" pos="0 0 -1.01498"/>
                  <site name="segment_16_centre" class="instrument"/>
                  <site name="joint_15" class="instrument" pos="-7.53237 0 0"/>
                  <site name="buoyancy+hydrodynamic_viscous_16_aft_site" class="spring_site" pos="-4.34882 0 0"/>
                  <site name="buoyancy+hydrodynamic_viscous_16_fwd_site" class="spring_site" pos="4.34882 0 0"/>
                  <body name="segment_17" pos="15.0647 0 0">
                    <inertial pos="0 0 0" mass="1.00498e+07" diaginertia="3.61121e+08 1.90063e+08 1.90063e+08"/>
                    <joint name="bend_16" class="bend" stiffness="1.9767e+12" damping="4.60571e+09" pos="-7.53237 0 0"/>
                    <geom name="segment_17_visual" class="visual" size="7.38172 15.941 7.4676" pos="0 0 -1.01498"/>
                    <site name="segment_17_centre" class="instrument"/>
                    <site name="joint_16" class="instrument" pos="-7.53237 0 0"/>
                    <site name="buoyancy+hydrodynamic_viscous_17_aft_site" class="spring_site" pos="-4.34882 0 0"/>
                    <site name="buoyancy+hydrodynamic_viscous_17_fwd_site" class="spring_site" pos="4.34882 0 0"/>
                    <body name="segment_18" pos="15.0647 0 0">
                      <inertial pos="0 0 0" mass="1.00498e+07" diaginertia="3.61121e+08 1.90063e+08 1.90063e+08"/>
                      <joint name="bend_17" class="bend" stiffness="1.9767e+12" damping="4.60571e+09" pos="-7.53237 0 0"/>
                      <geom name="segment_18_visual" class="visual" size="7.38172 15.941 7.4676" pos="0 0 -1.01498"/>
                      <site name="segment_18_centre" class="instrument"/>
                      <site name="joint_17" class="instrument" pos="-7.53237 0 0"/>
                      <site name="buoyancy+hydrodynamic_viscous_18_aft_site" class="spring_site" pos="-4.34882 0 0"/>
                      <site name="buoyancy+hydrodynamic_viscous_18_fwd_site" class="spring_site" pos="4.34882 0 0"/>
                      <body name="segment_19" pos="15.0647 0 0">
                        <inertial pos="5.68434e-14 0 0" mass="1.00498e+07" diaginertia="3.61121e+08 1.90063e+08 1.90063e+08"/>
                        <joint name="bend_18" class="bend" stiffness="1.9767e+12" damping="4.60571e+09" pos="-7.53237 0 0"/>
                        <geom name="segment_19_visual" class="visual" size="7.38172 15.941 7.4676" pos="0 0 -1.01498"/>
                        <site name="segment_19_centre" class="instrument"/>
                        <site name="joint_18" class="instrument" pos="-7.53237 0 0"/>
                        <site name="buoyancy+hydrodynamic_viscous_19_aft_site" class="spring_site" pos="-4.34882 0 0"/>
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
        <inertial pos="-2.84217e-14 0 0" mass="1.00498e+07" diaginertia="3.61121e+08 1.90063e+08 1.90063e+08"/>
        <joint name="bend_9" class="bend" stiffness="1.9767e+12" damping="4.60571e+09" pos="7.53237 0 0" axis="0 -1 0"/>
        <geom name="segment_9_visual" class="visual" size="7.38172 15.941 7.4676" pos="0 0 -1.01498"/>
        <site name="segment_9_centre" class="instrument"/>
        <site name="joint_8" class="instrument" pos="-7.53237 0 0"/>
        <site name="buoyancy+hydrodynamic_viscous_9_aft_site" class="spring_site" pos="-4.34882 0 0"/>
        <site name="buoyancy+hydrodynamic_viscous_9_fwd_site" class="spring_site" pos="4.34882 0 0"/>
        <body name="segment_8" pos="-15.0647 0 0">
          <inertial pos="2.84217e-14 0 0" mass="1.00498e+07" diaginertia="3.61121e+08 1.90063e+08 1.90063e+08"/>
          <joint name="bend_8" class="bend" stiffness="1.9767e+12" damping="4.60571e+09" pos="7.53237 0 0" axis="0 -1 0"/>
          <geom name="segment_8_visual" class="visual" size="7.38172 15.941 7.4676" pos="0 0 -1.01498"/>
          <site name="segment_8_centre" class="instrument"/>
          <site name="joint_7" class="instrument" pos="-7.53237 0 0"/>
          <site name="buoyancy+hydrodynamic_viscous_8_aft_site" class="spring_site" pos="-4.34882 0 0"/>
          <site name="buoyancy+hydrodynamic_viscous_8_fwd_site" class="spring_site" pos="4.34882 0 0"/>
          <body name="segment_7" pos="-15.0647 0 0">
            <inertial pos="-1.42109e-14 0 0" mass="1.00498e+07" diaginertia="3.61121e+08 1.90063e+08 1.90063e+08"/>
            <joint name="bend_7" class="bend" stiffness="1.9767e+12" damping="4.60571e+09" pos="7.53237 0 0" axis="0 -1 0"/>
            <geom name="segment_7_visual" class="visual" size="7.38172 15.941 7.4676" pos="0 0 -1.01498"/>
            <site name="segment_7_centre" class="instrument"/>
            <site name="joint_6" class="instrument" pos="-7.53237 0 0"/>
            <site name="buoyancy+hydrodynamic_viscous_7_aft_site" class="spring_site" pos="-4.34882 0 0"/>
            <site name="buoyancy+hydrodynamic_viscous_7_fwd_site" class="spring_site" pos="4.34882 0 0"/>
            <body name="segment_6" pos="-15.0647 0 0">
              <inertial pos="0 0 0" mass="1.00498e+07" diaginertia="3.61121e+08 1.90063e+08 1.90063e+08"/>
              <joint name="bend_6" class="bend" stiffness="1.9767e+12" damping="4.60571e+09" pos="7.53237 0 0" axis="0 -1 0"/>
              <geom name="segment_6_visual" class="visual" size="7.38172 15.941 7.4676" pos="0 0 -1.01498"/>
              <site name="segment_6_centre" class="instrument"/>
              <site name="joint_5" class="instrument" pos="-7.53237 0 0"/>
              <site name="buoyancy+hydrodynamic_viscous_6_aft_site" class="spring_site" pos="-4.34882 0 0"/>
              <site name="buoyancy+hydrodynamic_viscous_6_fwd_site" class="spring_site" pos="4.34882 0 0"/>
              <body name="segment_5" pos="-15.0647 0 0">
                <inertial pos="0 0 0" mass="1.00498e+07" diaginertia="3.61121e+08 1.90063e+08 1.90063e+08"/>
                <joint name="bend_5" class="bend" stiffness="1.9767e+12" damping="4.60571e+09" pos="7.53237 0 0" axis="0 -1 0"/>
                <geom name="segment_5_visual" class="visual" size="7.38172 15.941 7.4676" pos="0 0 -1.01498"/>
                <site name="segment_5_centre" class="instrument"/>
                <site name="joint_4" class="instrument" pos="-7.53237 0 0"/>
                <site name="buoyancy+hydrodynamic_viscous_5_aft_site" class="spring_site" pos="-4.34882 0 0"/>
                <site name="buoyancy+hydrodynamic_viscous_5_fwd_site" class="spring_site" pos="4.34882 0 0"/>
                <body name="segment_4" pos="-15.0647 0 0">
                  <inertial pos="1.42109e-14 0 0" mass="1.00498e+07" diaginertia="3.61121e+08 1.90063e+08 1.90063e+08"/>
                  <joint name="bend_4" class="bend" stiffness="1.9767e+12" damping="4.60571e+09" pos="7.53237 0 0" axis="0 -1 0"/>
                  <geom name="segment_4_visual" class="visual" size="7.38172 15.941 7.4676" pos="0 0 -1.01498"/>
                  <site name="segment_4_centre" class="instrument"/>
                  <site name="joint_3" class="instrument" pos="-7.53237 0 0"/>
                  <site name="buoyancy+hydrodynamic_viscous_4_aft_site" class="spring_site" pos="-4.34882 0 0"/>
                  <site name="buoyancy+hydrodynamic_viscous_4_fwd_site" class="spring_site" pos="4.34882 0 0"/>
                  <body name="segment_3" pos="-15.0647 0 0">
                    <inertial pos="-7.10543e-15 0 0" mass="1.00498e+07" diaginertia="3.61121e+08 1.90063e+08 1.90063e+08"/>
                    <joint name="bend_3" class="bend" stiffness="1.9767e+12" damping="4.60571e+09" pos="7.53237 0 0" axis="0 -1 0"/>
                    <geom name="segment_3_visual" class="visual" size="7.38172 15.941 7.4676" pos="0 0 -1.01498"/>
                    <site name="segment_3_centre" class="instrument"/>
                    <site name="joint_2" class="instrument" pos="-7.53237 0 0"/>
                    <site name="buoyancy+hydrodynamic_viscous_3_aft_site" class="spring_site" pos="-4.34882 0 0"/>
                    <site name="buoyancy+hydrodynamic_viscous_3_fwd_site" class="spring_site" pos="4.34882 0 0"/>
                    <body name="segment_2" pos="-15.0647 0 0">
                      <inertial pos="0 0 0" mass="1.00498e+07" diaginertia="3.61121e+08 1.90063e+08 1.90063e+08"/>
                      <joint name="bend_2" class="bend" stiffness="1.9767e+12" damping="4.60571e+09" pos="7.53237 0 0" axis="0 -1 0"/>
                      <geom name="segment_2_visual" class="visual" size="7.38172 15.941 7.4676" pos="0 0 -1.01498"/>
                      <site name="segment_2_centre" class="instrument"/>
                      <site name="joint_1" class="instrument" pos="-7.53237 0 0"/>
                      <site name="buoyancy+hydrodynamic_viscous_2_aft_site" class="spring_site" pos="-4.34882 0 0"/>
                      <site name="buoyancy+hydrodynamic_viscous_2_fwd_site" class="spring_site" pos="4.34882 0 0"/>
                      <body name="segment_1" pos="-15.0647 0 0">
                        <inertial pos="0 0 0" mass="1.00498e+07" diaginertia="3.61121e+08 1.90063e+08 1.90063e+08"/>
                        <joint name="bend_1" class="bend" stiffness="1.9767e+12" damping="4.60571e+09" pos="7.53237 0 0" axis="0 -1 0"/>
                        <geom name="segment_1_visual" class="visual" size="7.38172 15.941 7.4676" pos="0 0 -1.01498"/>
                        <site name="segment_1_centre" class="instrument"/>
                        <site name="joint_0" class="instrument" pos="-7.53237 0 0"/>
                        <site name="buoyancy+hydrodynamic_viscous_1_aft_site" class="spring_site" pos="-4.34882 0 0"/>
                        <site name="buoyancy+hydrodynamic_viscous_1_fwd_site" class="spring_site" pos="4.34882 0 0"/>
                        <body name="segment_0" pos="-15.0647 0 0">
                          <inertial pos="-8.88178e-16 0 0" mass="1.00498e+07" diaginertia="3.61121e+08 1.90063e+08 1.90063e+08"/>
                          <joint name="bend_0" class="bend" stiffness="1.9767e+12" damping="4.60571e+09" pos="7.53237 0 0" axis="0 -1 0"/>
                          <geom name="segment_0_visual" class="visual" size="7.38172 15.941 7.4676" pos="0 0 -1.01498"/>
                          <site name="segment_0_centre" class="instrument"/>
                          <site name="buoyancy+hydrodynamic_viscous_0_aft_site" class="spring_site" pos="-4.34882 0 0"/>
                          <site name="buoyancy+hydrodynamic_viscous_0_fwd_site" class="spring_site" pos="4.34882 0 0"/>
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
    <general name="buoyancy+hydrodynamic_viscous_0_aft" site="buoyancy+hydrodynamic_viscous_0_aft_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="4.92773e+07 -2.3024e+06 -267399"/>
    <general name="buoyancy+hydrodynamic_viscous_0_fwd" site="buoyancy+hydrodynamic_viscous_0_fwd_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="4.92773e+07 -2.3024e+06 -267399"/>
    <general name="buoyancy+hydrodynamic_viscous_1_aft" site="buoyancy+hydrodynamic_viscous_1_aft_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="4.92773e+07 -2.3024e+06 -267399"/>
    <general name="buoyancy+hydrodynamic_viscous_1_fwd" site="buoyancy+hydrodynamic_viscous_1_fwd_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="4.92773e+07 -2.3024e+06 -267399"/>
    <general name="buoyancy+hydrodynamic_viscous_2_aft" site="buoyancy+hydrodynamic_viscous_2_aft_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="4.92773e+07 -2.3024e+06 -267399"/>
    <general name="buoyancy+hydrodynamic_viscous_2_fwd" site="buoyancy+hydrodynamic_viscous_2_fwd_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="4.92773e+07 -2.3024e+06 -267399"/>
    <general name="buoyancy+hydrodynamic_viscous_3_aft" site="buoyancy+hydrodynamic_viscous_3_aft_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="4.92773e+07 -2.3024e+06 -267399"/>
    <general name="buoyancy+hydrodynamic_viscous_3_fwd" site="buoyancy+hydrodynamic_viscous_3_fwd_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="4.92773e+07 -2.3024e+06 -267399"/>
    <general name="buoyancy+hydrodynamic_viscous_4_aft" site="buoyancy+hydrodynamic_viscous_4_aft_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="4.92773e+07 -2.3024e+06 -267399"/>
    <general name="buoyancy+hydrodynamic_viscous_4_fwd" site="buoyancy+hydrodynamic_viscous_4_fwd_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="4.92773e+07 -2.3024e+06 -267399"/>
    <general name="buoyancy+hydrodynamic_viscous_5_aft" site="buoyancy+hydrodynamic_viscous_5_aft_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="4.92773e+07 -2.3024e+06 -267399"/>
    <general name="buoyancy+hydrodynamic_viscous_5_fwd" site="buoyancy+hydrodynamic_viscous_5_fwd_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="4.92773e+07 -2.3024e+06 -267399"/>
    <general name="buoyancy+hydrodynamic_viscous_6_aft" site="buoyancy+hydrodynamic_viscous_6_aft_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="4.92773e+07 -2.3024e+06 -267399"/>
    <general name="buoyancy+hydrodynamic_viscous_6_fwd" site="buoyancy+hydrodynamic_viscous_6_fwd_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="4.92773e+07 -2.3024e+06 -267399"/>
    <general name="buoyancy+hydrodynamic_viscous_7_aft" site="buoyancy+hydrodynamic_viscous_7_aft_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="4.92773e+07 -2.3024e+06 -267399"/>
    <general name="buoyancy+hydrodynamic_viscous_7_fwd" site="buoyancy+hydrodynamic_viscous_7_fwd_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="4.92773e+07 -2.3024e+06 -267399"/>
    <general name="buoyancy+hydrodynamic_viscous_8_aft" site="buoyancy+hydrodynamic_viscous_8_aft_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="4.92773e+07 -2.3024e+06 -267399"/>
    <general name="buoyancy+hydrodynamic_viscous_8_fwd" site="buoyancy+hydrodynamic_viscous_8_fwd_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="4.92773e+07 -2.3024e+06 -267399"/>
    <general name="buoyancy+hydrodynamic_viscous_9_aft" site="buoyancy+hydrodynamic_viscous_9_aft_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="4.92773e+07 -2.3024e+06 -267399"/>
    <general name="buoyancy+hydrodynamic_viscous_9_fwd" site="buoyancy+hydrodynamic_viscous_9_fwd_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="4.92773e+07 -2.3024e+06 -267399"/>
    <general name="buoyancy+hydrodynamic_viscous_10_aft" site="buoyancy+hydrodynamic_viscous_10_aft_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="4.92773e+07 -2.3024e+06 -267399"/>
    <general name="buoyancy+hydrodynamic_viscous_10_fwd" site="buoyancy+hydrodynamic_viscous_10_fwd_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="4.92773e+07 -2.3024e+06 -267399"/>
    <general name="buoyancy+hydrodynamic_viscous_11_aft" site="buoyancy+hydrodynamic_viscous_11_aft_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="4.92773e+07 -2.3024e+06 -267399"/>
    <general name="buoyancy+hydrodynamic_viscous_11_fwd" site="buoyancy+hydrodynamic_viscous_11_fwd_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="4.92773e+07 -2.3024e+06 -267399"/>
    <general name="buoyancy+hydrodynamic_viscous_12_aft" site="buoyancy+hydrodynamic_viscous_12_aft_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="4.92773e+07 -2.3024e+06 -267399"/>
    <general name="buoyancy+hydrodynamic_viscous_12_fwd" site="buoyancy+hydrodynamic_viscous_12_fwd_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="4.92773e+07 -2.3024e+06 -267399"/>
    <general name="buoyancy+hydrodynamic_viscous_13_aft" site="buoyancy+hydrodynamic_viscous_13_aft_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="4.92773e+07 -2.3024e+06 -267399"/>
    <general name="buoyancy+hydrodynamic_viscous_13_fwd" site="buoyancy+hydrodynamic_viscous_13_fwd_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="4.92773e+07 -2.3024e+06 -267399"/>
    <general name="buoyancy+hydrodynamic_viscous_14_aft" site="buoyancy+hydrodynamic_viscous_14_aft_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="4.92773e+07 -2.3024e+06 -267399"/>
    <general name="buoyancy+hydrodynamic_viscous_14_fwd" site="buoyancy+hydrodynamic_viscous_14_fwd_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="4.92773e+07 -2.3024e+06 -267399"/>
    <general name="buoyancy+hydrodynamic_viscous_15_aft" site="buoyancy+hydrodynamic_viscous_15_aft_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="4.92773e+07 -2.3024e+06 -267399"/>
    <general name="buoyancy+hydrodynamic_viscous_15_fwd" site="buoyancy+hydrodynamic_viscous_15_fwd_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="4.92773e+07 -2.3024e+06 -267399"/>
    <general name="buoyancy+hydrodynamic_viscous_16_aft" site="buoyancy+hydrodynamic_viscous_16_aft_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="4.92773e+07 -2.3024e+06 -267399"/>
    <general name="buoyancy+hydrodynamic_viscous_16_fwd" site="buoyancy+hydrodynamic_viscous_16_fwd_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="4.92773e+07 -2.3024e+06 -267399"/>
    <general name="buoyancy+hydrodynamic_viscous_17_aft" site="buoyancy+hydrodynamic_viscous_17_aft_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="4.92773e+07 -2.3024e+06 -267399"/>
    <general name="buoyancy+hydrodynamic_viscous_17_fwd" site="buoyancy+hydrodynamic_viscous_17_fwd_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="4.92773e+07 -2.3024e+06 -267399"/>
    <general name="buoyancy+hydrodynamic_viscous_18_aft" site="buoyancy+hydrodynamic_viscous_18_aft_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="4.92773e+07 -2.3024e+06 -267399"/>
    <general name="buoyancy+hydrodynamic_viscous_18_fwd" site="buoyancy+hydrodynamic_viscous_18_fwd_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="4.92773e+07 -2.3024e+06 -267399"/>
    <general name="buoyancy+hydrodynamic_viscous_19_aft" site="buoyancy+hydrodynamic_viscous_19_aft_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="4.92773e+07 -2.3024e+06 -267399"/>
    <general name="buoyancy+hydrodynamic_viscous_19_fwd" site="buoyancy+hydrodynamic_viscous_19_fwd_site" refsite="ground_reference" group="3" gear="0 0 1" biastype="affine" gainprm="0" biasprm="4.92773e+07 -2.3024e+06 -267399"/>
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
    <key name="rest" qpos="-5.888855107149003e-05 5.677323941493869e-17 1.3313720435095773e-18 -3.3871343583215725e-18 3.1281732903743815e-18 3.2472295540181867e-18 4.66551011292638e-18 6.067816152057709e-18 2.8542380769472905e-18 3.19347469332729e-18 1.1477298119015834e-18 -3.505167840346557e-18 5.170652646162835e-18 7.585698077418747e-18 7.615919633690721e-18 4.430288448863494e-18 8.439385517400366e-19 1.9047408463264894e-19 -3.941717179554748e-19 8.653499627348038e-19 4.5495825434349e-19"/>
  </keyframe>
</mujoco>
