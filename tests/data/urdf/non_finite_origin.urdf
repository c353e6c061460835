<?xml version="1.0"?>
<robot name="nan">
  <link name="palm"/>
  <link name="a"/>
  <joint name="j1" type="revolute"><origin xyz="nan 0 0"/><parent link="palm"/><child link="a"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
</robot>
