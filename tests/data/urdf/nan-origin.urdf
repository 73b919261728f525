<robot name="nan">
  <link name="a"/>
  <link name="b"/>
  <joint name="j" type="continuous">
    <parent link="a"/><child link="b"/>
    <origin xyz="0 NaN 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>
</robot>
