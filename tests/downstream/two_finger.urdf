<?xml version="1.0"?>
<!-- A user's own gripper for the downstream test: a palm and two prismatic fingers, the second
     mimicking the first, written as a user would (no graspdb settings). -->
<robot name="two_finger">
  <link name="base">
    <collision>
      <origin xyz="0 0 -0.015"/>
      <geometry><box size="0.04 0.16 0.03"/></geometry>
    </collision>
  </link>
  <joint name="left" type="prismatic">
    <parent link="base"/>
    <child link="left_finger"/>
    <origin xyz="0 0.07 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="0.06" effort="20" velocity="0.1"/>
  </joint>
  <link name="left_finger">
    <collision>
      <origin xyz="0 0 0.03"/>
      <geometry><box size="0.02 0.01 0.06"/></geometry>
    </collision>
  </link>
  <joint name="right" type="prismatic">
    <parent link="base"/>
    <child link="right_finger"/>
    <origin xyz="0 -0.07 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="0.06" effort="20" velocity="0.1"/>
    <mimic joint="left"/>
  </joint>
  <link name="right_finger">
    <collision>
      <origin xyz="0 0 0.03"/>
      <geometry><box size="0.02 0.01 0.06"/></geometry>
    </collision>
  </link>
</robot>
