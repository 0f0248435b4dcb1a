<!-- Invalid for eldyn (CC0): a floating base, <freejoint name="float"/>. -->
<mujoco model="free_joint">
  <worldbody>
    <body name="torso" pos="0 0 1">
      <freejoint name="float"/>
      <geom type="sphere" size="0.1" mass="1"/>
      <body name="arm" pos="0.2 0 0">
        <joint name="shoulder" axis="0 1 0"/>
        <geom type="capsule" fromto="0 0 0 0.3 0 0" size="0.03" mass="0.5"/>
      </body>
    </body>
  </worldbody>
</mujoco>
