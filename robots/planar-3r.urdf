<?xml version="1.0"?>
<!-- The planar 3R arm of textbook example 6.1 as URDF, written by hand: a1 = a2 = 0.5 m,
     a3 = 0.1 m, joints about z, the tool frame tool0 at the end of link 3 with its x-axis
     along the link. The links are massless, as in the example (an explicit zero mass, not a
     missing <inertial>). robots/planar-3r.yaml is the same arm in the planar convention;
     robots/planar-3r-urdf.yaml wraps this file with the task space [x, y, rz]. -->
<robot name="planar-3r">
  <link name="base_link"/>
  <joint name="j1" type="continuous">
    <parent link="base_link"/><child link="link1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="link1">
    <inertial><mass value="0"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial>
  </link>
  <joint name="j2" type="continuous">
    <parent link="link1"/><child link="link2"/>
    <origin xyz="0.5 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="link2">
    <inertial><mass value="0"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial>
  </link>
  <joint name="j3" type="continuous">
    <parent link="link2"/><child link="link3"/>
    <origin xyz="0.5 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="link3">
    <inertial><mass value="0"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial>
  </link>
  <joint name="tool0_fixed" type="fixed">
    <parent link="link3"/><child link="tool0"/>
    <origin xyz="0.1 0 0" rpy="0 0 0"/>
  </joint>
  <link name="tool0">
    <inertial><mass value="0"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial>
  </link>
</robot>
