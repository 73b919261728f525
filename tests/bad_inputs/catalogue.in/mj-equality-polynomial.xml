<mujoco><worldbody><body name="a"><joint name="j1" axis="0 0 1"/><inertial pos="0.5 0 0" mass="1" diaginertia="1 1 1"/>
<body name="b" pos="1 0 0"><joint name="j2" axis="0 0 1"/><inertial pos="0.5 0 0" mass="1" diaginertia="1 1 1"/></body></body></worldbody>
<equality>
<joint joint1="j2" joint2="j1" polycoef="0 1 0.5 0 0"/>
</equality></mujoco>
