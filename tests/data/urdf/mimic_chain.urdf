<?xml version="1.0"?>
<robot name="mimic_chain">
  <link name="palm"/>
  <link name="a"/>
  <link name="b"/>
  <link name="c"/>
  <joint name="lead" type="revolute"><parent link="palm"/><child link="a"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <joint name="middle" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/><limit lower="-2" upper="2" effort="1" velocity="1"/><mimic joint="lead" multiplier="2" offset="0.1"/></joint>
  <joint name="last" type="prismatic"><parent link="b"/><child link="c"/><axis xyz="1 0 0"/><limit lower="0" upper="0.5" effort="1" velocity="1"/><mimic joint="middle" multiplier="-0.5" offset="0.3"/></joint>
</robot>
