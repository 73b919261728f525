<mujoco model="ur5">
  <!-- Universal Robots UR5 (CB-series) from the manufacturer's published DH and mass
       tables, written for statics by scripts/dh_to_mjcf.py; compare robots/ur5.yaml. -->
  <compiler angle="radian"/>
  <default>
    <default class="ur5">
      <joint axis="0 0 1" range="-6.28318530718 6.28318530718"/>
      <site size="0.01"/>
    </default>
  </default>
  <worldbody>
    <body name="base" childclass="ur5">
      <inertial pos="0 0 0" mass="4" diaginertia="0.0044 0.0044 0.0072"/>
      <body name="shoulder_link" pos="0 0 0">
        <joint name="shoulder_pan_joint"/>
        <inertial pos="0 -0.00193 0.063549" mass="3.7" diaginertia="0.001 0.001 0.001"/>
        <body name="upper_arm_link" pos="0 0 0.089159" quat="0.707106781187 0.707106781187 0 0">
          <joint name="shoulder_lift_joint"/>
          <inertial pos="-0.2125 0 0.11336" mass="8.393" diaginertia="0.001 0.001 0.001"/>
          <body name="forearm_link" pos="-0.425 0 0">
            <joint name="elbow_joint"/>
            <inertial pos="-0.24225 0 0.0265" mass="2.275" diaginertia="0.001 0.001 0.001"/>
            <body name="wrist_1_link" pos="-0.39225 0 0">
              <joint name="wrist_1_joint"/>
              <inertial pos="0 -0.01634 0.10735" mass="1.219" diaginertia="0.001 0.001 0.001"/>
              <body name="wrist_2_link" pos="0 0 0.10915" quat="0.707106781187 0.707106781187 0 0">
                <joint name="wrist_2_joint"/>
                <inertial pos="0 0.01634 0.09285" mass="1.219" diaginertia="0.001 0.001 0.001"/>
                <body name="wrist_3_link" pos="0 0 0.09465" quat="0.707106781187 -0.707106781187 0 0">
                  <joint name="wrist_3_joint"/>
                  <inertial pos="0 0 0.081141" mass="0.1879" diaginertia="0.001 0.001 0.001"/>
                  <site name="tool0" pos="0 0 0.0823" quat="1.0 0 0 0"/>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
