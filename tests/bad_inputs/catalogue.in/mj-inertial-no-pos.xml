<mujoco model="m">
  <worldbody>
    <body name="a">
      <joint name="j"/>
      <inertial mass="1" diaginertia="1 1 1"/>
    </body>
  </worldbody>
</mujoco>
