<robot name="loop">
  <link name="root"/>
  <link name="a"/>
  <link name="b"/>
  <joint name="r" type="fixed"><parent link="root"/><child link="c"/></joint>
  <link name="c"/>
  <joint name="ab" type="continuous"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/></joint>
  <joint name="ba" type="continuous"><parent link="b"/><child link="a"/><axis xyz="0 0 1"/></joint>
</robot>
