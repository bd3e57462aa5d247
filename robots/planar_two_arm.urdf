<?xml version="1.0"?>
<robot name="planar_two_arm">
  <link name="base_link">
    <visual><origin xyz="0 0 0.05" rpy="0 0 0"/><geometry><cylinder radius="0.05" length="0.1"/></geometry></visual>
    <collision><origin xyz="0 0 0.05" rpy="0 0 0"/><geometry><cylinder radius="0.05" length="0.1"/></geometry></collision>
  </link>
  <link name="spine_link_swivel">
    <visual><origin xyz="0 0 0.05" rpy="0 0 0"/><geometry><cylinder radius="0.04" length="0.08000000000000002"/></geometry></visual>
    <collision><origin xyz="0 0 0.05" rpy="0 0 0"/><geometry><cylinder radius="0.04" length="0.08000000000000002"/></geometry></collision>
  </link>
  <joint name="spine_swivel" type="revolute">
    <parent link="base_link"/><child link="spine_link_swivel"/>
    <origin xyz="0 0 0.10" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0" upper="3.0" effort="50" velocity="1.5"/>
  </joint>
  <link name="spine_link_pitch">
    <visual><origin xyz="0 0 0.125" rpy="0 0 0"/><geometry><cylinder radius="0.04" length="0.2"/></geometry></visual>
    <collision><origin xyz="0 0 0.125" rpy="0 0 0"/><geometry><cylinder radius="0.04" length="0.2"/></geometry></collision>
  </link>
  <joint name="spine_pitch" type="revolute">
    <parent link="spine_link_swivel"/><child link="spine_link_pitch"/>
    <origin xyz="0 0 0.10" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.0" upper="3.0" effort="50" velocity="1.5"/>
  </joint>
  <link name="spine_link_twist">
    <visual><origin xyz="0 0 0.025" rpy="0 0 0"/><geometry><cylinder radius="0.04" length="0.04000000000000001"/></geometry></visual>
    <collision><origin xyz="0 0 0.025" rpy="0 0 0"/><geometry><cylinder radius="0.04" length="0.04000000000000001"/></geometry></collision>
  </link>
  <joint name="spine_twist" type="revolute">
    <parent link="spine_link_pitch"/><child link="spine_link_twist"/>
    <origin xyz="0 0 0.25" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0" upper="3.0" effort="50" velocity="1.5"/>
  </joint>
  <link name="shoulders">
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><box size="0.04 0.3 0.04"/></geometry></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><box size="0.04 0.3 0.04"/></geometry></collision>
  </link>
  <joint name="shoulder_mount" type="fixed">
    <parent link="spine_link_twist"/><child link="shoulders"/>
    <origin xyz="0 0 0.07" rpy="0 0 0"/>
  </joint>
  <link name="left_link1">
    <visual><origin xyz="0.1 0 0" rpy="0 0 0"/><geometry><box size="0.17 0.04 0.04"/></geometry></visual>
    <collision><origin xyz="0.1 0 0" rpy="0 0 0"/><geometry><box size="0.17 0.04 0.04"/></geometry></collision>
  </link>
  <joint name="left_joint1" type="revolute">
    <parent link="shoulders"/><child link="left_link1"/>
    <origin xyz="0 0.15 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.6" upper="2.6" effort="50" velocity="1.5"/>
  </joint>
  <link name="left_link2">
    <visual><origin xyz="0.09 0 0" rpy="0 0 0"/><geometry><box size="0.153 0.04 0.04"/></geometry></visual>
    <collision><origin xyz="0.09 0 0" rpy="0 0 0"/><geometry><box size="0.153 0.04 0.04"/></geometry></collision>
  </link>
  <joint name="left_joint2" type="revolute">
    <parent link="left_link1"/><child link="left_link2"/>
    <origin xyz="0.2 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.6" upper="2.6" effort="50" velocity="1.5"/>
  </joint>
  <link name="left_link3">
    <visual><origin xyz="0.05 0 0" rpy="0 0 0"/><geometry><box size="0.085 0.04 0.04"/></geometry></visual>
    <collision><origin xyz="0.05 0 0" rpy="0 0 0"/><geometry><box size="0.085 0.04 0.04"/></geometry></collision>
  </link>
  <joint name="left_joint3" type="revolute">
    <parent link="left_link2"/><child link="left_link3"/>
    <origin xyz="0.18 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.6" upper="2.6" effort="50" velocity="1.5"/>
  </joint>
  <link name="left_effector"/>
  <joint name="left_effector_mount" type="fixed">
    <parent link="left_link3"/><child link="left_effector"/>
    <origin xyz="0.1 0 0" rpy="0 0 0"/>
  </joint>
  <link name="right_link1">
    <visual><origin xyz="0.1 0 0" rpy="0 0 0"/><geometry><box size="0.17 0.04 0.04"/></geometry></visual>
    <collision><origin xyz="0.1 0 0" rpy="0 0 0"/><geometry><box size="0.17 0.04 0.04"/></geometry></collision>
  </link>
  <joint name="right_joint1" type="revolute">
    <parent link="shoulders"/><child link="right_link1"/>
    <origin xyz="0 -0.15 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.6" upper="2.6" effort="50" velocity="1.5"/>
  </joint>
  <link name="right_link2">
    <visual><origin xyz="0.09 0 0" rpy="0 0 0"/><geometry><box size="0.153 0.04 0.04"/></geometry></visual>
    <collision><origin xyz="0.09 0 0" rpy="0 0 0"/><geometry><box size="0.153 0.04 0.04"/></geometry></collision>
  </link>
  <joint name="right_joint2" type="revolute">
    <parent link="right_link1"/><child link="right_link2"/>
    <origin xyz="0.2 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.6" upper="2.6" effort="50" velocity="1.5"/>
  </joint>
  <link name="right_link3">
    <visual><origin xyz="0.05 0 0" rpy="0 0 0"/><geometry><box size="0.085 0.04 0.04"/></geometry></visual>
    <collision><origin xyz="0.05 0 0" rpy="0 0 0"/><geometry><box size="0.085 0.04 0.04"/></geometry></collision>
  </link>
  <joint name="right_joint3" type="revolute">
    <parent link="right_link2"/><child link="right_link3"/>
    <origin xyz="0.18 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.6" upper="2.6" effort="50" velocity="1.5"/>
  </joint>
  <link name="right_effector"/>
  <joint name="right_effector_mount" type="fixed">
    <parent link="right_link3"/><child link="right_effector"/>
    <origin xyz="0.1 0 0" rpy="0 0 0"/>
  </joint>
</robot>
