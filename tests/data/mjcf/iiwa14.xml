<!-- Generated from models/iiwa14.urdf by scripts/urdf-to-mjcf
     (tests/mujoco/urdf_to_mjcf.cpp, MuJoCo 2.2.2): mj_loadXML of
     the URDF with <compiler discardvisual="true" fusestatic="false"/>,
     then mj_saveLastXML with 17 significant digits. Do not edit: regenerate.
     Licence: that of the URDF (tests/data/SOURCES.md). -->
<mujoco model="iiwa14">
  <compiler angle="radian" autolimits="true"/>
  <size njmax="500" nconmax="100"/>
  <default/>
  <worldbody>
    <body name="base" pos="0 0 0">
      <body name="iiwa_link_0" pos="0 0 0">
        <inertial pos="-0.10000000000000001 0 0.070000000000000007" quat="0.70710678118654757 0 0 0.70710678118654757" mass="5" diaginertia="0.059999999999999998 0.050000000000000003 0.029999999999999999"/>
        <body name="iiwa_link_1" pos="0 0 0.1575">
          <inertial pos="0 -0.029999999999999999 0.12" quat="0.70710678118654757 0 0 0.70710678118654757" mass="5.7599999999999998" diaginertia="0.033300000000000003 0.033000000000000002 0.0123"/>
          <joint name="iiwa_joint_1" pos="0 0 0" axis="0 0 1" range="-2.9670597283900002 2.9670597283900002" damping="0.5"/>
          <body name="iiwa_link_2" pos="0 0 0.20250000000000001" quat="0 0 0.70710678118654768 0.70710678118654735">
            <inertial pos="0.00029999999999999997 0.058999999999999997 0.042000000000000003" quat="0.70710678118654757 0.70710678118654757 0 0" mass="6.3499999999999996" diaginertia="0.030499999999999999 0.0304 0.010999999999999999"/>
            <joint name="iiwa_joint_2" pos="0 0 0" axis="0 0 1" range="-2.09439510239 2.09439510239" damping="0.5"/>
            <body name="iiwa_link_3" pos="0 0.20449999999999999 0" quat="0 0 0.70710678118654768 0.70710678118654735">
              <inertial pos="0 0.029999999999999999 0.13" mass="3.5" diaginertia="0.025000000000000001 0.023800000000000002 0.0076"/>
              <joint name="iiwa_joint_3" pos="0 0 0" axis="0 0 1" range="-2.9670597283900002 2.9670597283900002" damping="0.5"/>
              <body name="iiwa_link_4" pos="0 0 0.2155" quat="0.70710678118654735 0.70710678118654768 0 0">
                <inertial pos="0 0.067000000000000004 0.034000000000000002" quat="0.70710678118654757 0.70710678118654757 0 0" mass="3.5" diaginertia="0.017000000000000001 0.016400000000000001 0.0060000000000000001"/>
                <joint name="iiwa_joint_4" pos="0 0 0" axis="0 0 1" range="-2.09439510239 2.09439510239" damping="0.5"/>
                <body name="iiwa_link_5" pos="0 0.1845 0" quat="0 0 0.70710678118654735 0.70710678118654768">
                  <inertial pos="0.0001 0.021000000000000001 0.075999999999999998" mass="3.5" diaginertia="0.01 0.0086999999999999994 0.0044900000000000001"/>
                  <joint name="iiwa_joint_5" pos="0 0 0" axis="0 0 1" range="-2.9670597283900002 2.9670597283900002" damping="0.5"/>
                  <body name="iiwa_link_6" pos="0 0 0.2155" quat="0.70710678118654735 0.70710678118654768 0 0">
                    <inertial pos="0 0.00059999999999999995 0.00040000000000000002" mass="1.8" diaginertia="0.0048999999999999998 0.0047000000000000002 0.0035999999999999999"/>
                    <joint name="iiwa_joint_6" pos="0 0 0" axis="0 0 1" range="-2.09439510239 2.09439510239" damping="0.5"/>
                    <body name="iiwa_link_7" pos="0 0.081000000000000003 0" quat="0 0 0.70710678118654735 0.70710678118654768">
                      <inertial pos="0 0 0.02" mass="1.2" diaginertia="0.001 0.001 0.001"/>
                      <joint name="iiwa_joint_7" pos="0 0 0" axis="0 0 1" range="-3.0543261909899999 3.0543261909899999" damping="0.5"/>
                      <body name="iiwa_link_ee_kuka" pos="0 0 0.044999999999999998"/>
                      <body name="iiwa_link_ee" pos="0 0 0.044999999999999998" quat="0.70710678118654735 0 -0.70710678118654768 0"/>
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
