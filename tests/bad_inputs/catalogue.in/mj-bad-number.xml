<mujoco model="m">
  <worldbody>
    <body name="a" pos="0 0 1e999">
      <joint name="j"/>
    </body>
  </worldbody>
</mujoco>
