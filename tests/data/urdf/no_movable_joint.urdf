<?xml version="1.0"?>
<robot name="no_movable">
  <link name="palm"/>
  <link name="a"/>
  <joint name="weld" type="fixed"><parent link="palm"/><child link="a"/></joint>
</robot>
