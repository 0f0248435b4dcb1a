<!-- Generated from tests/data/urdf/pr2_arm.urdf by scripts/urdf-to-mjcf
     (tests/mujoco/urdf_to_mjcf.cpp, MuJoCo 2.2.2): mj_loadXML of
     the URDF with <compiler discardvisual="true" fusestatic="false"/>,
     then mj_saveLastXML with 17 significant digits. Do not edit: regenerate.
     Licence: that of the URDF (tests/data/SOURCES.md). -->
<mujoco model="pr2_torso_right_arm">
  <compiler angle="radian" autolimits="true"/>
  <size njmax="500" nconmax="100"/>
  <default/>
  <worldbody>
    <body name="base_link" pos="0 0 0">
      <inertial pos="-0.060999999999999999 0 0.29299999999999998" quat="0.97359844313486044 0.0017635542774407092 -0.22806530910440609 -0.0094433142909941571" mass="116" diaginertia="6.2938848215010736 5.6692450764568045 3.0417723116271316"/>
      <body name="torso_lift_link" pos="-0.050000000000000003 0 0.73967499999999997">
        <inertial pos="-0.10000000000000001 0 -0.088499999999999995" quat="0.99933535842726784 0.0076262481971119062 0.035452851150483404 0.0037117490192499786" mass="36.248046000000002" diaginertia="2.7830748220463595 2.5104500693067258 0.51458072243191655"/>
        <joint name="torso_lift_joint" pos="0 0 0" axis="0 0 1" type="slide" range="0 0.31" damping="20000"/>
        <body name="imu_link" pos="-0.029770000000000001 -0.1497 0.16400000000000001" quat="0 0 1 0">
          <inertial pos="0 0 0" quat="0.70710678118654757 0.70710678118654757 0 0" mass="0.001" diaginertia="0.0001 0.0001 9.9999999999999995e-07"/>
        </body>
        <body name="r_shoulder_pan_link" pos="0 -0.188 0">
          <inertial pos="-0.001201 0.024513 -0.098230999999999999" quat="0.92748204667916601 -0.08765609062656686 0.074059520544811866 -0.35582109307988635" mass="25.799322" diaginertia="0.93420134354102902 0.8377005252117532 0.24203263939721872"/>
          <joint name="r_shoulder_pan_joint" pos="0 0 0" axis="0 0 1" range="-2.2853981634 0.71460183660300003" damping="10"/>
          <body name="r_shoulder_lift_link" pos="0.10000000000000001 0 0">
            <inertial pos="0.021950000000000001 -0.02664 -0.031269999999999999" quat="0.79177917043755686 0.47801366075846746 0.23898450273666941 0.2957618853760739" mass="2.7498800000000001" diaginertia="0.026187368693980632 0.020730163313329025 0.015168089652690342"/>
            <joint name="r_shoulder_lift_joint" pos="0 0 0" axis="0 1 0" range="-0.52359999999999995 1.3963000000000001" damping="10"/>
            <body name="r_upper_arm_roll_link" pos="0 0 0">
              <inertial pos="0 0 0" mass="0.10000000000000001" diaginertia="0.01 0.01 0.01"/>
              <joint name="r_upper_arm_roll_joint" pos="0 0 0" axis="1 0 0" range="-3.8999999999999999 0.80000000000000004" damping="0.10000000000000001"/>
              <body name="r_upper_arm_link" pos="0 0 0">
                <inertial pos="0.21398 -0.016209999999999999 -0.00020000000000000001" quat="-0.04501956521959391 0.69746230510369245 -0.088537019578219189 0.70970470469843216" mass="6.01769" diaginertia="0.076138485232324166 0.074930655272408594 0.01513268653526728"/>
                <body name="r_elbow_flex_link" pos="0.40000000000000002 0 0">
                  <inertial pos="0.01014 0.00032000000000000003 -0.012109999999999999" quat="0.30878390372616882 0.64679667047238965 0.63907671216649597 0.27908336358858982" mass="1.90327" diaginertia="0.004418516239031973 0.0039647676565656006 0.0030897687844024333"/>
                  <joint name="r_elbow_flex_joint" pos="0 0 0" axis="0 1 0" range="-2.3212999999999999 0" damping="1"/>
                  <body name="r_forearm_roll_link" pos="0 0 0">
                    <inertial pos="0 0 0" mass="0.10000000000000001" diaginertia="0.01 0.01 0.01"/>
                    <joint name="r_forearm_roll_joint" pos="0 0 0" axis="1 0 0" damping="0.10000000000000001"/>
                    <body name="r_forearm_link" pos="0 0 0">
                      <inertial pos="0.18790999999999999 -0.00017000000000000001 -0.0091199999999999996" quat="-0.00058659445861364247 0.72628607585814231 -0.003968693348210814 0.68738085614499767" mass="2.5796800000000002" diaginertia="0.016632586642306661 0.015077544915993441 0.003608917121699915"/>
                      <body name="r_wrist_flex_link" pos="0.32100000000000001 0 0">
                        <inertial pos="-0.00157 0 -0.00075000000000000002" quat="0.69597592706342259 0.69641143572505315 -0.12355973330171574 0.12394197612588143" mass="0.61402000000000001" diaginertia="0.00065277143381554524 0.00064339106681473516 0.00019824412936971981"/>
                        <joint name="r_wrist_flex_joint" pos="0 0 0" axis="0 1 0" range="-2.0939999999999999 0" damping="0.10000000000000001"/>
                        <body name="r_wrist_roll_link" pos="0 0 0">
                          <inertial pos="0 0 0" mass="0.10000000000000001" diaginertia="0.01 0.01 0.01"/>
                          <joint name="r_wrist_roll_joint" pos="0 0 0" axis="1 0 0" damping="0.10000000000000001"/>
                          <body name="r_gripper_palm_link" pos="0 0 0">
                            <inertial pos="0.066229999999999997 0.00052999999999999998 -0.0011900000000000001" quat="-0.018184166188997583 0.70627352540675903 0.016077118987405926 0.70752284037660862" mass="0.58006999999999997" diaginertia="0.00086563651390565211 0.00067817787266766997 0.00035147110342667874"/>
                            <body name="r_gripper_led_frame" pos="0.051299999999999998 0 0.024400000000000002"/>
                            <body name="r_gripper_motor_accelerometer_link" pos="0 0 0">
                              <inertial pos="0 0 0" mass="0.001" diaginertia="0.001 0.001 0.001"/>
                            </body>
                            <body name="r_gripper_tool_frame" pos="0.17999999999999999 0 0"/>
                          </body>
                        </body>
                      </body>
                    </body>
                    <body name="r_forearm_cam_frame" pos="0.13500000000000001 0 0.043999999999999997" quat="0.67928782958939848 0.67928782958607226 -0.19638748578810389 0.19638748578714227">
                      <inertial pos="0 0 0" mass="0.01" diaginertia="0.001 0.001 0.001"/>
                      <body name="r_forearm_cam_optical_frame" pos="0 0 0" quat="0.50000000000244826 -0.5 0.49999999999755168 -0.5"/>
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
</mujoco>
