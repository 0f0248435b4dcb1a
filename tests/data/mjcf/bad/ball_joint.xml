<!-- Invalid for eldyn (CC0): the second joint, unnamed, is a ball joint. -->
<mujoco model="ball_joint">
  <worldbody>
    <body name="upper" pos="0 0 1">
      <joint name="hip" axis="0 1 0"/>
      <geom type="capsule" fromto="0 0 0 0 0 -0.4" size="0.04" mass="2"/>
      <body name="lower" pos="0 0 -0.4">
        <joint type="ball"/>
        <geom type="capsule" fromto="0 0 0 0 0 -0.4" size="0.03" mass="1"/>
      </body>
    </body>
  </worldbody>
</mujoco>
