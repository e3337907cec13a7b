<?xml version="1.0"?>
<!-- A one-joint arm whose collision box has a negative side (tests/cli/bad/urdf_collision_negative_box.yaml). -->
<robot name="bad_box">
  <link name="base"/>
  <link name="arm">
    <inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
    <collision name="arm_box"><origin xyz="0.2 0 0"/><geometry><box size="0.4 -0.05 0.05"/></geometry></collision>
  </link>
  <joint name="j1" type="revolute"><parent link="base"/><child link="arm"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="10" velocity="2"/></joint>
</robot>
