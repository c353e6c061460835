<?xml version="1.0"?>
<robot name="self_mimic">
  <link name="palm"/>
  <link name="a"/>
  <link name="b"/>
  <joint name="j1" type="revolute"><parent link="palm"/><child link="a"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <joint name="echo" type="revolute"><parent link="palm"/><child link="b"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/><mimic joint="echo"/></joint>
</robot>
