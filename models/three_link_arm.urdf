<?xml version="1.0"?>
<!-- A 3-joint planar arm: the Scorbot's shoulder, elbow and wrist pitch, all in the x-z plane,
     gravity along -z, each joint turning about -y (q = 0 horizontal, positive q raises the link).
     Where the values come from:
       upper_arm, forearm: the paper's Table 1 (point masses 12.1 kg and 3.59 kg at 0.30 m and
         0.41 m), so that joints 1-2 are the paper's arm;
       wrist: the Scorbot ER-4u's wrist pitch to gripper tip, 145 mm (Intelitek's ER-4u
         specification); its mass, 0.5 kg, is an estimate for the wrist motor and gripper (the
         specification gives only the arm's total, 10.8 kg), spread as a uniform rod:
         centre of mass at 72.5 mm, inertia m L^2 / 12 = 8.76e-4 kg m^2 about the axes across it.
       limits: the ER-4u's published ranges (shoulder +130/-35 deg, elbow +/-130 deg,
         wrist pitch +/-130 deg), kept as data; the simulation does not enforce them.
       a fixed tool frame at the gripper tip (a frame without mass, welded to the wrist). -->
<robot name="three_link_arm">
  <link name="world"/>
  <joint name="shoulder" type="revolute">
    <parent link="world"/>
    <child link="upper_arm"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.6109" upper="2.2689" effort="120" velocity="1.0"/>
  </joint>
  <link name="upper_arm">
    <inertial>
      <origin xyz="0.30 0 0" rpy="0 0 0"/>
      <mass value="12.1"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
  </link>
  <joint name="elbow" type="revolute">
    <parent link="upper_arm"/>
    <child link="forearm"/>
    <origin xyz="0.30 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-2.2689" upper="2.2689" effort="40" velocity="1.0"/>
  </joint>
  <link name="forearm">
    <inertial>
      <origin xyz="0.41 0 0" rpy="0 0 0"/>
      <mass value="3.59"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
  </link>
  <joint name="wrist_pitch" type="revolute">
    <parent link="forearm"/>
    <child link="wrist"/>
    <origin xyz="0.41 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-2.2689" upper="2.2689" effort="5" velocity="2.0"/>
  </joint>
  <link name="wrist">
    <inertial>
      <origin xyz="0.0725 0 0" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="8.76e-4" iyz="0" izz="8.76e-4"/>
    </inertial>
  </link>
  <joint name="tool" type="fixed">
    <parent link="wrist"/>
    <child link="tool_tip"/>
    <origin xyz="0.145 0 0" rpy="0 0 0"/>
  </joint>
  <link name="tool_tip"/>
</robot>
