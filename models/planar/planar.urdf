<?xml version="1.0"?>
<!-- The paper's Section IV planar mobile manipulator (Table I), motion in the x-y plane with
     gravity along -y. The rover body R is the root link; its height y_r and pitch q_R are passive
     virtual joints declared in model.yaml. Arm A is co-located with R's centre of mass, B at the
     end of A; both joints turn about z and q_A, q_B are measured from R's x axis and A's x axis.
     Only izz matters for planar motion; ixx = iyy = izz keeps each tensor physical
     (triangle inequality) for simulators. -->
<robot name="planar_mobile_manipulator">
  <link name="R">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="43.5"/>
      <inertia ixx="32e-3" iyy="32e-3" izz="32e-3" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <link name="A">
    <inertial>
      <origin xyz="0.20 0 0" rpy="0 0 0"/>
      <mass value="9.5"/>
      <inertia ixx="4.3e-3" iyy="4.3e-3" izz="4.3e-3" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <link name="B">
    <inertial>
      <origin xyz="0.14 0 0" rpy="0 0 0"/>
      <mass value="5.0"/>
      <inertia ixx="6.1e-3" iyy="6.1e-3" izz="6.1e-3" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="q_A" type="continuous">
    <parent link="R"/>
    <child link="A"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="q_B" type="continuous">
    <parent link="A"/>
    <child link="B"/>
    <origin xyz="0.25 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>
</robot>
