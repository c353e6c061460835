<?xml version="1.0"?>
<robot name="scaled_mesh">
  <link name="palm"><collision><origin xyz="0.01 0 0" rpy="0 0 0"/><geometry><mesh filename="../../../examples/data/hands/barrett-bh8-280/meshes/collision/base_link_cylinder.obj" scale="2 0.5 3"/></geometry></collision></link>
  <link name="finger"><collision><origin xyz="0.01 0 0" rpy="0 0 0"/><geometry><mesh filename="file://../../../examples/data/hands/barrett-bh8-280/meshes/collision/prox_link_cylinder.obj"/></geometry></collision></link>
  <joint name="j1" type="continuous"><parent link="palm"/><child link="finger"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
</robot>
