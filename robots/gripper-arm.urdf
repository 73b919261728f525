<?xml version="1.0"?>
<!-- A small arm (yaw, shoulder, elbow) with a two-finger gripper whose fingers are coupled:
     'drive' opens finger a, and finger b mirrors it through <mimic multiplier="-1">.
     Written for statics' README and tests; numbers are round, not a real product. -->
<robot name="gripper-arm">
  <link name="base"/>
  <link name="upper"><inertial><origin xyz="0 0 0.15"/><mass value="3.0"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial></link>
  <link name="arm"><inertial><origin xyz="0.2 0 0"/><mass value="2.0"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial></link>
  <link name="forearm"><inertial><origin xyz="0.15 0 0"/><mass value="1.2"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial></link>
  <link name="finger_a"><inertial><origin xyz="0.04 0 0"/><mass value="0.1"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial></link>
  <link name="finger_b"><inertial><origin xyz="0.04 0 0"/><mass value="0.1"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial></link>
  <link name="pad_b"/>
  <joint name="yaw" type="revolute">
    <parent link="base"/><child link="upper"/><axis xyz="0 0 1"/>
    <limit lower="-3.0" upper="3.0" effort="40" velocity="2"/>
  </joint>
  <joint name="shoulder" type="revolute">
    <parent link="upper"/><child link="arm"/><origin xyz="0 0 0.3"/><axis xyz="0 -1 0"/>
    <limit lower="-1.5" upper="1.5" effort="40" velocity="2"/>
  </joint>
  <joint name="elbow" type="revolute">
    <parent link="arm"/><child link="forearm"/><origin xyz="0.4 0 0"/><axis xyz="0 -1 0"/>
    <limit lower="-2.5" upper="2.5" effort="20" velocity="2"/>
  </joint>
  <joint name="drive" type="revolute">
    <parent link="forearm"/><child link="finger_a"/><origin xyz="0.3 0 0.02"/><axis xyz="0 1 0"/>
    <limit lower="0" upper="0.6" effort="5" velocity="1"/>
  </joint>
  <joint name="mirror" type="revolute">
    <parent link="forearm"/><child link="finger_b"/><origin xyz="0.3 0 -0.02"/><axis xyz="0 1 0"/>
    <limit lower="-0.5" upper="0" effort="5" velocity="1"/>
    <mimic joint="drive" multiplier="-1" offset="0"/>
  </joint>
  <joint name="pad" type="fixed">
    <parent link="finger_b"/><child link="pad_b"/><origin xyz="0.08 0 0"/>
  </joint>
</robot>
