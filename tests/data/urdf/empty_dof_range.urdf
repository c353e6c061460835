<?xml version="1.0"?>
<robot name="empty_dof_range">
  <link name="palm"/>
  <link name="a"/>
  <link name="b"/>
  <joint name="lead" type="revolute"><parent link="palm"/><child link="a"/><axis xyz="0 0 1"/><limit lower="0" upper="1" effort="1" velocity="1"/></joint>
  <joint name="follow" type="revolute"><parent link="palm"/><child link="b"/><axis xyz="0 0 1"/><limit lower="0" upper="1" effort="1" velocity="1"/><mimic joint="lead" multiplier="1" offset="2"/></joint>
</robot>
