<mujoco>
  <!-- Defaults of robots/puma560.xml: every joint turns about its body's z axis. -->
  <default>
    <joint axis="0 0 1"/>
  </default>
</mujoco>
