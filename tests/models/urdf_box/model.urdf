<?xml version="1.0"?>
<!-- A floating box with a hinged flap, in URDF: tests/test_urdf.cpp includes it from SDF
     (sdformat converts it). Both links are solids of 500 kg/m^3, so the robot floats. -->
<robot name="urdf_box">
  <link name="base">
    <!-- 0.1 x 0.1 x 0.05 m, 0.25 kg: I = m/12 (b^2 + c^2) about each axis -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.25"/>
      <inertia ixx="2.6041667e-4" ixy="0" ixz="0" iyy="2.6041667e-4" iyz="0" izz="4.1666667e-4"/>
    </inertial>
    <collision name="hull">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.1 0.1 0.05"/></geometry>
    </collision>
  </link>
  <link name="flap">
    <!-- 0.1 x 0.04 x 0.02 m, 0.04 kg, centred 0.02 m out from the hinge -->
    <inertial>
      <origin xyz="0 0.02 0" rpy="0 0 0"/>
      <mass value="0.04"/>
      <inertia ixx="6.6666667e-6" ixy="0" ixz="0" iyy="3.4666667e-5" iyz="0" izz="3.8666667e-5"/>
    </inertial>
    <collision name="blade">
      <origin xyz="0 0.02 0" rpy="0 0 0"/>
      <geometry><box size="0.1 0.04 0.02"/></geometry>
    </collision>
  </link>
  <joint name="hinge" type="revolute">
    <parent link="base"/>
    <child link="flap"/>
    <origin xyz="0 0.05 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.8" upper="0.8" effort="1" velocity="2"/>
  </joint>
</robot>
