<?xml version="1.0"?>
<!-- The paper's 2-link Scorbot arm (Table 1, CONTROL.md 2.1) as URDF: point masses at the link
     tips (m1 = 12.1 kg at L1 = 0.30 m, m2 = 3.59 kg at L2 = 0.41 m), no rotational inertia.
     The arm moves in the x-z plane, gravity along -z (URDF's convention, 9.81 m/s^2 by default):
     each joint turns about -y, so q = 0 is horizontal and a positive q raises the link, as in
     eq. 67. The joints are continuous because eq. 67 has no limits. -->
<robot name="scorbot_2link">
  <link name="world"/>
  <joint name="shoulder" type="continuous">
    <parent link="world"/>
    <child link="upper_arm"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
  </joint>
  <link name="upper_arm">
    <inertial>
      <origin xyz="0.30 0 0" rpy="0 0 0"/>
      <mass value="12.1"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
  </link>
  <joint name="elbow" type="continuous">
    <parent link="upper_arm"/>
    <child link="forearm"/>
    <origin xyz="0.30 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
  </joint>
  <link name="forearm">
    <inertial>
      <origin xyz="0.41 0 0" rpy="0 0 0"/>
      <mass value="3.59"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
  </link>
</robot>
