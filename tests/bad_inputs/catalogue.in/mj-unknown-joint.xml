<mujoco model="m">
  <worldbody>
    <body name="a">
      <joint name="j" type="hnige"/>
    </body>
  </worldbody>
</mujoco>
