<!-- Invalid MJCF (CC0): the joint type "rotary" does not exist; MuJoCo's parser says so. -->
<mujoco model="broken">
  <worldbody>
    <body name="link" pos="0 0 1">
      <joint name="j" type="rotary" axis="0 0 1"/>
      <geom type="sphere" size="0.1" mass="1"/>
    </body>
  </worldbody>
</mujoco>
