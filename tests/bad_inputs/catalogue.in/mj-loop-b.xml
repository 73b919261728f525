<mujoco>
  <include file="mj-loop-a.xml"/>
</mujoco>
