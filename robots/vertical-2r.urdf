<?xml version="1.0"?>
<!-- The vertical 2R arm of textbook example 6.2 as URDF, written by hand: l1 = l2 = 0.8 m,
     m1 = 100 kg and m2 = 50 kg with their centres of mass at mid-link, joints about z; the
     arm moves in the x-y plane and gravity (set by robots/vertical-2r-urdf.yaml) is along -y.
     In URDF a link's frame sits at its joint, so mid-link is xyz="0.4 0 0". -->
<robot name="vertical-2r">
  <link name="base_link"/>
  <joint name="shoulder" type="revolute">
    <parent link="base_link"/><child link="link1"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.14159" upper="3.14159" effort="2000" velocity="1"/>
  </joint>
  <link name="link1">
    <inertial><origin xyz="0.4 0 0"/><mass value="100"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial>
  </link>
  <joint name="elbow" type="revolute">
    <parent link="link1"/><child link="link2"/>
    <origin xyz="0.8 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.14159" upper="3.14159" effort="1000" velocity="1"/>
  </joint>
  <link name="link2">
    <inertial><origin xyz="0.4 0 0"/><mass value="50"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial>
  </link>
  <joint name="tool0_fixed" type="fixed">
    <parent link="link2"/><child link="tool0"/>
    <origin xyz="0.8 0 0"/>
  </joint>
  <link name="tool0">
    <inertial><mass value="0"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial>
  </link>
</robot>
