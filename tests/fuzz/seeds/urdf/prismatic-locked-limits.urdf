<?xml version="1.0"?>
<!-- Hand-made seed: every joint kind fbverify reads, rotated origins and inertials, a full
     inertia tensor, limits, and elements urdfdom reads but fbverify ignores. -->
<robot name="seed">
  <material name="grey"><color rgba="0.5 0.5 0.5 1"/></material>
  <link name="base">
    <inertial>
      <origin xyz="0 0 0.1" rpy="0.1 -0.2 0.3"/>
      <mass value="2.0"/>
      <inertia ixx="0.02" ixy="0.001" ixz="-0.002" iyy="0.03" iyz="0.0005" izz="0.04"/>
    </inertial>
    <visual><geometry><box size="0.1 0.1 0.1"/></geometry><material name="grey"/></visual>
  </link>
  <link name="slider"><inertial><mass value="0.5"/><inertia ixx="1e-3" iyy="1e-3" izz="1e-3"/></inertial></link>
  <link name="arm"><inertial><origin xyz="0.2 0 0"/><mass value="1"/><inertia ixx="0.01" iyy="0.012" izz="0.013"/></inertial></link>
  <link name="tool"/>
  <link name="hand"><inertial><mass value="0.25"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4"/></inertial></link>
  <joint name="lift" type="prismatic">
    <parent link="base"/><child link="slider"/>
    <origin xyz="0 0 0.2"/><axis xyz="0 0 1"/>
    <limit lower="-0.1" upper="0.1" effort="100" velocity="1"/>
  </joint>
  <joint name="shoulder" type="revolute">
    <parent link="slider"/><child link="arm"/>
    <origin xyz="0 0 0.05" rpy="0 1.5707963 0"/><axis xyz="0 0.6 0.8"/>
    <limit lower="-1.5" upper="1.5" effort="10" velocity="1"/>
    <dynamics damping="0.1"/>
  </joint>
  <joint name="mount" type="fixed">
    <parent link="arm"/><child link="tool"/><origin xyz="0.4 0 0"/>
  </joint>
  <joint name="wrist" type="continuous">
    <parent link="tool"/><child link="hand"/><axis xyz="1 0 0"/>
  </joint>
</robot>
