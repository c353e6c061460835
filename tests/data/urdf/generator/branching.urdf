<?xml version="1.0"?>
<!-- A finger link carrying two movable joints: not a serial chain. -->
<robot name="branching">
  <link name="palm"><collision><geometry><box size="0.1 0.1 0.02"/></geometry></collision></link>
  <joint name="base" type="revolute">
    <parent link="palm"/><child link="proximal"/>
    <axis xyz="1 0 0"/><limit lower="0" upper="1" effort="1" velocity="1"/>
  </joint>
  <link name="proximal"><collision><geometry><box size="0.02 0.02 0.05"/></geometry></collision></link>
  <joint name="tip_a" type="revolute">
    <parent link="proximal"/><child link="tip_a_link"/>
    <axis xyz="1 0 0"/><limit lower="0" upper="1" effort="1" velocity="1"/>
  </joint>
  <link name="tip_a_link"><collision><geometry><sphere radius="0.01"/></geometry></collision></link>
  <joint name="tip_b" type="revolute">
    <parent link="proximal"/><child link="tip_b_link"/>
    <axis xyz="1 0 0"/><limit lower="0" upper="1" effort="1" velocity="1"/>
  </joint>
  <link name="tip_b_link"><collision><geometry><sphere radius="0.01"/></geometry></collision></link>
</robot>
