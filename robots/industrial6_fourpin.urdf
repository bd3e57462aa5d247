<?xml version="1.0"?>
<robot name="industrial6_fourpin">
  <link name="base_link">
    <visual><origin xyz="0 0 0.06" rpy="0 0 0"/><geometry><cylinder radius="0.09" length="0.12"/></geometry></visual>
    <collision><origin xyz="0 0 0.06" rpy="0 0 0"/><geometry><cylinder radius="0.09" length="0.12"/></geometry></collision>
  </link>
  <link name="link1">
    <visual><origin xyz="0 0 0.1" rpy="0 0 0"/><geometry><cylinder radius="0.053" length="0.16000000000000003"/></geometry></visual>
    <collision><origin xyz="0 0 0.1" rpy="0 0 0"/><geometry><cylinder radius="0.053" length="0.16000000000000003"/></geometry></collision>
  </link>
  <joint name="joint1" type="revolute">
    <parent link="base_link"/><child link="link1"/>
    <origin xyz="0 0 0.12" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0" upper="3.0" effort="50" velocity="1.5"/>
  </joint>
  <link name="link2">
    <visual><origin xyz="0 0 0.175" rpy="0 0 0"/><geometry><cylinder radius="0.046" length="0.27999999999999997"/></geometry></visual>
    <collision><origin xyz="0 0 0.175" rpy="0 0 0"/><geometry><cylinder radius="0.046" length="0.27999999999999997"/></geometry></collision>
  </link>
  <joint name="joint2" type="revolute">
    <parent link="link1"/><child link="link2"/>
    <origin xyz="0 0 0.20" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0" upper="2.0" effort="50" velocity="1.5"/>
  </joint>
  <link name="link3">
    <visual><origin xyz="0 0 0.15" rpy="0 0 0"/><geometry><cylinder radius="0.03899999999999999" length="0.24"/></geometry></visual>
    <collision><origin xyz="0 0 0.15" rpy="0 0 0"/><geometry><cylinder radius="0.03899999999999999" length="0.24"/></geometry></collision>
  </link>
  <joint name="joint3" type="revolute">
    <parent link="link2"/><child link="link3"/>
    <origin xyz="0 0 0.35" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.6" upper="2.6" effort="50" velocity="1.5"/>
  </joint>
  <link name="link4">
    <visual><origin xyz="0 0 0.05" rpy="0 0 0"/><geometry><cylinder radius="0.032" length="0.08000000000000002"/></geometry></visual>
    <collision><origin xyz="0 0 0.05" rpy="0 0 0"/><geometry><cylinder radius="0.032" length="0.08000000000000002"/></geometry></collision>
  </link>
  <joint name="joint4" type="revolute">
    <parent link="link3"/><child link="link4"/>
    <origin xyz="0 0 0.30" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0" upper="3.0" effort="50" velocity="1.5"/>
  </joint>
  <link name="link5">
    <visual><origin xyz="0 0 0.04" rpy="0 0 0"/><geometry><cylinder radius="0.024999999999999994" length="0.064"/></geometry></visual>
    <collision><origin xyz="0 0 0.04" rpy="0 0 0"/><geometry><cylinder radius="0.024999999999999994" length="0.064"/></geometry></collision>
  </link>
  <joint name="joint5" type="revolute">
    <parent link="link4"/><child link="link5"/>
    <origin xyz="0 0 0.10" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.1" upper="2.1" effort="50" velocity="1.5"/>
  </joint>
  <link name="link6">
    <visual><origin xyz="0 0 0.025" rpy="0 0 0"/><geometry><cylinder radius="0.017999999999999995" length="0.04000000000000001"/></geometry></visual>
    <collision><origin xyz="0 0 0.025" rpy="0 0 0"/><geometry><cylinder radius="0.017999999999999995" length="0.04000000000000001"/></geometry></collision>
  </link>
  <joint name="joint6" type="revolute">
    <parent link="link5"/><child link="link6"/>
    <origin xyz="0 0 0.08" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.1" upper="3.1" effort="50" velocity="1.5"/>
  </joint>
  <link name="palm">
    <visual><origin xyz="0 0 0.005" rpy="0 0 0"/><geometry><box size="0.1 0.1 0.01"/></geometry></visual>
    <collision><origin xyz="0 0 0.005" rpy="0 0 0"/><geometry><box size="0.1 0.1 0.01"/></geometry></collision>
  </link>
  <joint name="palm_mount" type="fixed">
    <parent link="link6"/><child link="palm"/>
    <origin xyz="0 0 0.05" rpy="0 0 0"/>
  </joint>
  <link name="pin1">
    <visual><origin xyz="0 0 0.04" rpy="0 0 0"/><geometry><cylinder radius="0.003" length="0.06"/></geometry></visual>
    <collision><origin xyz="0 0 0.04" rpy="0 0 0"/><geometry><cylinder radius="0.003" length="0.06"/></geometry></collision>
  </link>
  <joint name="pin1_joint" type="prismatic">
    <parent link="palm"/><child link="pin1"/>
    <origin xyz="0 0 0.01" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0.006" upper="0.045" effort="50" velocity="0.05"/>
  </joint>
  <link name="pin2">
    <visual><origin xyz="0 0 0.04" rpy="0 0 0"/><geometry><cylinder radius="0.003" length="0.06"/></geometry></visual>
    <collision><origin xyz="0 0 0.04" rpy="0 0 0"/><geometry><cylinder radius="0.003" length="0.06"/></geometry></collision>
  </link>
  <joint name="pin2_joint" type="prismatic">
    <parent link="palm"/><child link="pin2"/>
    <origin xyz="0 0 0.01" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0.006" upper="0.045" effort="50" velocity="0.05"/>
  </joint>
  <link name="pin3">
    <visual><origin xyz="0 0 0.04" rpy="0 0 0"/><geometry><cylinder radius="0.003" length="0.06"/></geometry></visual>
    <collision><origin xyz="0 0 0.04" rpy="0 0 0"/><geometry><cylinder radius="0.003" length="0.06"/></geometry></collision>
  </link>
  <joint name="pin3_joint" type="prismatic">
    <parent link="palm"/><child link="pin3"/>
    <origin xyz="0 0 0.01" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="0.006" upper="0.045" effort="50" velocity="0.05"/>
  </joint>
  <link name="pin4">
    <visual><origin xyz="0 0 0.04" rpy="0 0 0"/><geometry><cylinder radius="0.003" length="0.06"/></geometry></visual>
    <collision><origin xyz="0 0 0.04" rpy="0 0 0"/><geometry><cylinder radius="0.003" length="0.06"/></geometry></collision>
  </link>
  <joint name="pin4_joint" type="prismatic">
    <parent link="palm"/><child link="pin4"/>
    <origin xyz="0 0 0.01" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0.006" upper="0.045" effort="50" velocity="0.05"/>
  </joint>
</robot>
