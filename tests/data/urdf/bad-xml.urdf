<robot name="broken">
  <link name="a">
  <link name="b"/>
</robot>
