<?xml version="1.0"?>
<robot name="two_roots">
  <link name="palm"/>
  <link name="a"/>
  <link name="stray"/>
  <joint name="j1" type="revolute"><parent link="palm"/><child link="a"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
</robot>
