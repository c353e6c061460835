<?xml version="1.0"?>
<robot name="unreadable_mesh">
  <link name="palm"><collision><origin xyz="0.01 0 0" rpy="0 0 0"/><geometry><mesh filename="not_a_mesh.obj"/></geometry></collision></link>
  <link name="a"/>
  <joint name="j1" type="revolute"><parent link="palm"/><child link="a"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
</robot>
