<?xml version="1.0"?>
<!-- A small gripper for the hand-policy generator's tests: a palm with a fixed base plate above
     a dummy root, a continuous wrist-like turn of the left finger's carriage, prismatic fingers
     (the right one slides along -y and mimics the left with multiplier -1 and a 5 mm offset,
     so both close toward the middle), fixed pads, and a mesh
     pad scaled by 0.001 from millimetres. -->
<robot name="test_gripper">
  <link name="root"/>
  <joint name="root_to_palm" type="fixed">
    <parent link="root"/>
    <child link="palm"/>
    <origin xyz="0 0 0.01" rpy="0 0 0.3"/>
  </joint>
  <link name="palm">
    <collision>
      <origin xyz="0 0 -0.02"/>
      <geometry><box size="0.04 0.18 0.04"/></geometry>
    </collision>
  </link>
  <joint name="palm_to_plate" type="fixed">
    <parent link="palm"/>
    <child link="plate"/>
    <origin xyz="0 0 0.002" rpy="0.1 0 0"/>
  </joint>
  <link name="plate">
    <collision><geometry><cylinder radius="0.03" length="0.004"/></geometry></collision>
  </link>
  <joint name="left_turn" type="continuous">
    <parent link="palm"/>
    <child link="left_carriage"/>
    <origin xyz="0 0.06 0.005"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="left_carriage"/>
  <joint name="left_slide" type="prismatic">
    <parent link="left_carriage"/>
    <child link="left_finger"/>
    <origin xyz="0 0.01 0" rpy="0 0 0.2"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="0.05" effort="10" velocity="0.1"/>
  </joint>
  <link name="left_finger">
    <collision>
      <origin xyz="0 0 0.02"/>
      <geometry><box size="0.02 0.01 0.04"/></geometry>
    </collision>
  </link>
  <joint name="left_pad_joint" type="fixed">
    <parent link="left_finger"/>
    <child link="left_pad"/>
    <origin xyz="0 -0.006 0.03" rpy="0 0.2 0"/>
  </joint>
  <link name="left_pad">
    <collision>
      <geometry><mesh filename="pad.obj" scale="0.001 0.001 0.001"/></geometry>
    </collision>
  </link>
  <joint name="right_slide" type="prismatic">
    <parent link="palm"/>
    <child link="right_finger"/>
    <origin xyz="0 -0.07 0.005"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.06" upper="0.01" effort="10" velocity="0.1"/>
    <mimic joint="left_slide" multiplier="-1" offset="0.005"/>
  </joint>
  <link name="right_finger">
    <collision>
      <origin xyz="0 0 0.02"/>
      <geometry><box size="0.02 0.01 0.04"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0.004 0.045"/>
      <geometry><sphere radius="0.006"/></geometry>
    </collision>
  </link>
</robot>
