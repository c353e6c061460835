<?xml version="1.0"?>
<robot name="mimic_of_fixed">
  <link name="palm"/>
  <link name="a"/>
  <link name="b"/>
  <joint name="weld" type="fixed"><parent link="palm"/><child link="a"/></joint>
  <joint name="j2" type="revolute"><parent link="palm"/><child link="b"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/><mimic joint="weld"/></joint>
</robot>
