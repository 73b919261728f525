<robot name="odd">
  <link name="a"/>
  <link name="b"/>
  <joint name="hinge" type="ball"><parent link="a"/><child link="b"/></joint>
</robot>
