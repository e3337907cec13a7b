<?xml version="1.0"?>
<!-- puma_book_cell written by trajkit robots --export-urdf -->
<robot name="puma_book_cell">
  <link name="base"/>
  <link name="link0">
    <collision name="pedestal">
      <origin xyz="0 0 -0.38" rpy="0 -0 0"/>
      <geometry><cylinder radius="0.12" length="0.56"/></geometry>
    </collision>
    <visual name="pedestal">
      <origin xyz="0 0 -0.38" rpy="0 -0 0"/>
      <geometry><cylinder radius="0.12" length="0.56"/></geometry>
    </visual>
  </link>
  <joint name="base_joint" type="fixed">
    <parent link="base"/>
    <child link="link0"/>
    <origin xyz="0 0 0.66" rpy="0 -0 0"/>
  </joint>
  <link name="link1">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="1.3122898098291254e-33" iyz="-2.143131898507868e-17" izz="0.35"/>
    </inertial>
    <collision name="shoulder">
      <origin xyz="0 0 0" rpy="0 -0 0"/>
      <geometry><cylinder radius="0.11" length="0.2"/></geometry>
    </collision>
    <visual name="shoulder">
      <origin xyz="0 0 0" rpy="0 -0 0"/>
      <geometry><cylinder radius="0.11" length="0.2"/></geometry>
    </visual>
  </link>
  <joint name="joint1" type="revolute">
    <parent link="link0"/>
    <child link="link1"/>
    <origin xyz="0 0 0" rpy="0 -0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.792526803190927" upper="2.792526803190927" effort="97.6" velocity="2"/>
  </joint>
  <link name="link2">
    <inertial>
      <origin xyz="0.216 0 0.149" rpy="0 0 0"/>
      <mass value="17.4"/>
      <inertia ixx="0.13" ixy="0" ixz="0" iyy="0.524" iyz="0" izz="0.539"/>
    </inertial>
    <collision name="upper_arm">
      <origin xyz="0.216 0 0.149" rpy="0 1.5707963267948966 -0"/>
      <geometry><cylinder radius="0.07" length="0.432"/></geometry>
    </collision>
    <visual name="upper_arm">
      <origin xyz="0.216 0 0.149" rpy="0 1.5707963267948966 -0"/>
      <geometry><cylinder radius="0.07" length="0.432"/></geometry>
    </visual>
    <collision name="upper_arm__cap_a">
      <origin xyz="0 0 0.149" rpy="0 1.5707963267948966 -0"/>
      <geometry><sphere radius="0.07"/></geometry>
    </collision>
    <visual name="upper_arm__cap_a">
      <origin xyz="0 0 0.149" rpy="0 1.5707963267948966 -0"/>
      <geometry><sphere radius="0.07"/></geometry>
    </visual>
    <collision name="upper_arm__cap_b">
      <origin xyz="0.432 0 0.149" rpy="0 1.5707963267948966 -0"/>
      <geometry><sphere radius="0.07"/></geometry>
    </collision>
    <visual name="upper_arm__cap_b">
      <origin xyz="0.432 0 0.149" rpy="0 1.5707963267948966 -0"/>
      <geometry><sphere radius="0.07"/></geometry>
    </visual>
  </link>
  <joint name="joint2" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0 0 0" rpy="-1.5707963267948966 -0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.9269908169872414" upper="0.7853981633974483" effort="186.4" velocity="2"/>
  </joint>
  <link name="link3">
    <inertial>
      <origin xyz="0 -0.07 4.286263797015737e-18" rpy="0 0 0"/>
      <mass value="4.8"/>
      <inertia ixx="0.066" ixy="0" ixz="0" iyy="0.0125" iyz="4.500576986866523e-18" izz="0.086"/>
    </inertial>
    <collision name="forearm">
      <origin xyz="0 -0.165 1.0103336092965665e-17" rpy="1.5707963267948966 -0 0"/>
      <geometry><cylinder radius="0.045" length="0.33"/></geometry>
    </collision>
    <visual name="forearm">
      <origin xyz="0 -0.165 1.0103336092965665e-17" rpy="1.5707963267948966 -0 0"/>
      <geometry><cylinder radius="0.045" length="0.33"/></geometry>
    </visual>
    <collision name="forearm__cap_a">
      <origin xyz="0 0 0" rpy="1.5707963267948966 -0 0"/>
      <geometry><sphere radius="0.045"/></geometry>
    </collision>
    <visual name="forearm__cap_a">
      <origin xyz="0 0 0" rpy="1.5707963267948966 -0 0"/>
      <geometry><sphere radius="0.045"/></geometry>
    </visual>
    <collision name="forearm__cap_b">
      <origin xyz="0 -0.33 2.020667218593133e-17" rpy="1.5707963267948966 -0 0"/>
      <geometry><sphere radius="0.045"/></geometry>
    </collision>
    <visual name="forearm__cap_b">
      <origin xyz="0 -0.33 2.020667218593133e-17" rpy="1.5707963267948966 -0 0"/>
      <geometry><sphere radius="0.045"/></geometry>
    </visual>
  </link>
  <joint name="joint3" type="revolute">
    <parent link="link2"/>
    <child link="link3"/>
    <origin xyz="0.432 0 0.149" rpy="0 -0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.7853981633974483" upper="3.9269908169872414" effort="89.4" velocity="2"/>
  </joint>
  <link name="link4">
    <inertial>
      <origin xyz="0 1.1634144591899855e-18 0.414" rpy="0 0 0"/>
      <mass value="0.82"/>
      <inertia ixx="0.0018" ixy="0" ixz="0" iyy="0.0018" iyz="3.061616997868382e-20" izz="0.0013"/>
    </inertial>
    <collision name="wrist">
      <origin xyz="0 0 0.433" rpy="-1.5707963267948966 -0 0"/>
      <geometry><sphere radius="0.065"/></geometry>
    </collision>
    <visual name="wrist">
      <origin xyz="0 0 0.433" rpy="-1.5707963267948966 -0 0"/>
      <geometry><sphere radius="0.065"/></geometry>
    </visual>
  </link>
  <joint name="joint4" type="revolute">
    <parent link="link3"/>
    <child link="link4"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 -0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.9198621771937625" upper="2.9670597283903604" effort="24.2" velocity="4"/>
  </joint>
  <link name="link5">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.34"/>
      <inertia ixx="0.0003" ixy="0" ixz="0" iyy="0.0003" iyz="6.123233995736769e-21" izz="0.0004"/>
    </inertial>
    <collision name="flange">
      <origin xyz="0 -0.038 2.326828918379971e-18" rpy="1.5707963267948966 -0 0"/>
      <geometry><cylinder radius="0.04" length="0.036000000000000004"/></geometry>
    </collision>
    <visual name="flange">
      <origin xyz="0 -0.038 2.326828918379971e-18" rpy="1.5707963267948966 -0 0"/>
      <geometry><cylinder radius="0.04" length="0.036000000000000004"/></geometry>
    </visual>
  </link>
  <joint name="joint5" type="revolute">
    <parent link="link4"/>
    <child link="link5"/>
    <origin xyz="0 0 0.433" rpy="-1.5707963267948966 -0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.7453292519943295" upper="1.7453292519943295" effort="20.1" velocity="4"/>
  </joint>
  <link name="link6">
    <inertial>
      <origin xyz="0 0 0.088" rpy="0 0 0"/>
      <mass value="0.09"/>
      <inertia ixx="0.00015" ixy="0" ixz="0" iyy="0.00015" iyz="0" izz="4e-05"/>
    </inertial>
    <collision name="gripper">
      <origin xyz="0 0 0.10600000000000001" rpy="0 -0 0"/>
      <geometry><box size="0.08 0.04 0.1"/></geometry>
    </collision>
    <visual name="gripper">
      <origin xyz="0 0 0.10600000000000001" rpy="0 -0 0"/>
      <geometry><box size="0.08 0.04 0.1"/></geometry>
    </visual>
  </link>
  <joint name="joint6" type="revolute">
    <parent link="link5"/>
    <child link="link6"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 -0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-4.642575810304916" upper="4.642575810304916" effort="21.3" velocity="4"/>
  </joint>
  <link name="tool"/>
  <joint name="tool_joint" type="fixed">
    <parent link="link6"/>
    <child link="tool"/>
    <origin xyz="0 0 0.156" rpy="0 -0 0"/>
  </joint>
</robot>
