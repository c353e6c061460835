<?xml version="1.0"?>
<robot name="wheel">
  <link name="palm"/>
  <link name="wheel"/>
  <joint name="spin" type="continuous"><parent link="palm"/><child link="wheel"/><axis xyz="0 0 2"/></joint>
</robot>
