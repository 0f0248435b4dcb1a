<!-- Written for eldyn's tests (tests/mujoco/test_mjcf.cpp), CC0: one small tree with every
     feature of the MJCF reader (docs/formats.md, MJCF):
     - base: no joint, welded to the world (its mass is fixed, it does not move)
     - carriage: a slide joint (anchor pos given: a slide moves the same wherever it is), with
       armature, damping, frictionloss and a range
     - shoulder: two hinge joints in one body, each about its own anchor (jnt_pos != 0), the
       first with ref != 0 (qpos0), an axis not of unit length; full inertia tensor
     - forearm: a hinge with an anchor off the body origin, inertia from a capsule geom
       (density), and two children: the welded hand (sphere geom) and a sliding finger
     - angles in degrees (MuJoCo's default), gravity not along -z, damping from a default class -->
<mujoco model="features">
  <compiler angle="degree" autolimits="true"/>
  <option gravity="0.4 -0.3 -9.7"/>
  <default>
    <joint damping="0.05"/>
    <default class="wrist">
      <joint damping="0.4" armature="0.01"/>
    </default>
  </default>
  <worldbody>
    <body name="base" pos="0 0 0.1">
      <geom type="box" size="0.1 0.1 0.05" mass="3"/>
      <body name="carriage" pos="0.1 0 0.05" euler="0 0 30">
        <joint name="slide" type="slide" axis="1 0.2 0" pos="0.05 0.02 0" range="-0.2 0.3"
               damping="2.5" armature="0.1" frictionloss="0.3"/>
        <inertial pos="0.02 0 0.01" mass="1.5" diaginertia="0.01 0.012 0.008"/>
        <body name="shoulder" pos="0 0.05 0.1" euler="10 20 30">
          <joint name="yaw" type="hinge" axis="0 0 2" pos="0.02 -0.01 0.03" ref="15"
                 armature="0.02" frictionloss="0.05"/>
          <joint name="pitch" type="hinge" axis="0 1 0" pos="0 0.01 -0.02" range="-60 60"
                 frictionloss="0.1"/>
          <inertial pos="0.05 0.01 -0.02" mass="2.2"
                    fullinertia="0.021 0.018 0.011 0.0012 -0.0008 0.0005"/>
          <body name="forearm" pos="0.3 0 0" quat="0.9 0.1 -0.2 0.3">
            <joint name="elbow" class="wrist" axis="0 1 1" pos="-0.1 0 0.02" ref="-10"/>
            <geom type="capsule" fromto="0 0 0 0.25 0 0" size="0.03" density="1000"/>
            <body name="hand" pos="0.25 0 0" euler="0 90 0">
              <geom type="sphere" size="0.05" mass="0.4" pos="0.03 0 0.01"/>
            </body>
            <body name="finger" pos="0.2 0.03 0">
              <joint name="finger" type="slide" axis="0 1 0" range="0 0.04" damping="1.5"/>
              <inertial pos="0 0.01 0" mass="0.1" diaginertia="1e-4 2e-4 1.5e-4"/>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
