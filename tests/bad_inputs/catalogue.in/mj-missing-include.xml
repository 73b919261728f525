<mujoco model="m">
  <include file="parts/missing.xml"/>
</mujoco>
