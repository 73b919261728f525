<mujoco model="loop">
  <include file="mj-loop-b.xml"/>
</mujoco>
