<!-- Generated from models/ur5.urdf by scripts/urdf-to-mjcf
     (tests/mujoco/urdf_to_mjcf.cpp, MuJoCo 2.2.2): mj_loadXML of
     the URDF with <compiler discardvisual="true" fusestatic="false"/>,
     then mj_saveLastXML with 17 significant digits. Do not edit: regenerate.
     Licence: that of the URDF (tests/data/SOURCES.md). -->
<mujoco model="ur5">
  <compiler angle="radian" autolimits="true"/>
  <size njmax="500" nconmax="100"/>
  <default/>
  <worldbody>
    <body name="base_link" pos="0 0 0">
      <inertial pos="0 0 0" quat="0.5 0.5 -0.5 0.5" mass="4" diaginertia="0.0071999999999999998 0.0044333315599999999 0.0044333315599999999"/>
      <body name="shoulder_link" pos="0 0 0.089159000000000002">
        <inertial pos="0 0 0" mass="3.7000000000000002" diaginertia="0.010267495893 0.010267495893 0.0066600000000000001"/>
        <joint name="shoulder_pan_joint" pos="0 0 0" axis="0 0 1" range="-6.2831853071800001 6.2831853071800001"/>
        <body name="upper_arm_link" pos="0 0.13585 0" quat="0.70710678118827874 0 0.70710678118481629 0">
          <inertial pos="0 0 0.28000000000000003" mass="8.3930000000000007" diaginertia="0.22689067591000001 0.22689067591000001 0.0151074"/>
          <joint name="shoulder_lift_joint" pos="0 0 0" axis="0 1 0" range="-6.2831853071800001 6.2831853071800001"/>
          <body name="forearm_link" pos="0 -0.1197 0.42499999999999999">
            <inertial pos="0 0 0.25" mass="2.2749999999999999" diaginertia="0.049443313555999999 0.049443313555999999 0.0040949999999999997"/>
            <joint name="elbow_joint" pos="0 0 0" axis="0 1 0" range="-3.1415926535900001 3.1415926535900001"/>
            <body name="wrist_1_link" pos="0 0 0.39224999999999999" quat="0.70710678118827874 0 0.70710678118481629 0">
              <inertial pos="0 0 0" quat="0.5 0.5 -0.5 0.5" mass="1.2190000000000001" diaginertia="0.21942 0.11117275553100001 0.11117275553100001"/>
              <joint name="wrist_1_joint" pos="0 0 0" axis="0 1 0" range="-6.2831853071800001 6.2831853071800001"/>
              <body name="wrist_2_link" pos="0 0.092999999999999999 0">
                <inertial pos="0 0 0" quat="0.5 0.5 -0.5 0.5" mass="1.2190000000000001" diaginertia="0.21942 0.11117275553100001 0.11117275553100001"/>
                <joint name="wrist_2_joint" pos="0 0 0" axis="0 0 1" range="-6.2831853071800001 6.2831853071800001"/>
                <body name="wrist_3_link" pos="0 0 0.094649999999999998">
                  <inertial pos="0 0 0" quat="0.5 0.5 -0.5 0.5" mass="0.18790000000000001" diaginertia="0.033821999999999998 0.0171364731454 0.0171364731454"/>
                  <joint name="wrist_3_joint" pos="0 0 0" axis="0 1 0" range="-6.2831853071800001 6.2831853071800001"/>
                  <body name="ee_link" pos="0 0.082299999999999998 0" quat="0.70710678118827874 0 0 0.70710678118481629">
                    <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
                  </body>
                  <body name="tool0" pos="0 0.082299999999999998 0" quat="0.70710678118827874 -0.70710678118481629 0 0">
                    <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
      <body name="base" pos="0 0 0" quat="0 0 0 -1">
        <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
      </body>
    </body>
  </worldbody>
</mujoco>
