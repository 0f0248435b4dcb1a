<?xml version="1.0"?>
<!-- An SDF model saved as .xml (CC0), which eldyn does not read: the loaders' message for SDF. -->
<sdf version="1.7">
  <model name="arm">
    <link name="base"/>
  </model>
</sdf>
