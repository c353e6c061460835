<?xml version="1.0"?>
<robot name="missing_link">
  <link name="palm"/>
  <joint name="knuckle" type="revolute"><parent link="palm"/><child link="ghost"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
</robot>
