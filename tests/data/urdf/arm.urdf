<?xml version="1.0"?>
<!-- A test arm for the URDF loader: a rotated fixed mount, a non-unit revolute axis, a
     continuous elbow, a prismatic slide, a camera on a branch off the tool path, a link with
     no <inertial> (carriage), a mass on the root link, and a tool flange beyond the slide.
     Expected values in tests/urdf.rs are derived by hand from this layout. -->
<robot name="test-arm">
  <link name="world">
    <inertial><origin xyz="0 0 0.1"/><mass value="5"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial>
  </link>
  <joint name="mount" type="fixed">
    <parent link="world"/><child link="base"/>
    <origin xyz="0 0 0.5" rpy="0 0 1.5707963267948966"/>
  </joint>
  <link name="base"/>
  <joint name="shoulder" type="revolute">
    <parent link="base"/><child link="upper"/>
    <axis xyz="0 2 0"/>
    <limit lower="-3" upper="3" effort="120" velocity="2"/>
  </joint>
  <link name="upper">
    <inertial><origin xyz="0.3 0 0"/><mass value="2"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial>
  </link>
  <joint name="camera_mount" type="fixed">
    <parent link="upper"/><child link="camera"/>
    <origin xyz="0.1 0 0.05"/>
  </joint>
  <link name="camera">
    <inertial><mass value="0.5"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial>
  </link>
  <joint name="elbow" type="continuous">
    <parent link="upper"/><child link="fore"/>
    <origin xyz="0.6 0 0"/>
    <axis xyz="0 1 0"/>
  </joint>
  <link name="fore">
    <inertial><origin xyz="0.2 0 0"/><mass value="1"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial>
  </link>
  <joint name="slide" type="prismatic">
    <parent link="fore"/><child link="carriage"/>
    <origin xyz="0.4 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="0.2" effort="100" velocity="0.5"/>
  </joint>
  <link name="carriage"/>
  <joint name="flange" type="fixed">
    <parent link="carriage"/><child link="tool0"/>
    <origin xyz="0.05 0 0"/>
  </joint>
  <link name="tool0">
    <inertial><mass value="0.3"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial>
  </link>
</robot>
