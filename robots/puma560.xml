<mujoco model="puma560">
  <!-- Unimation PUMA 560 from the standard DH table and link masses of robots/puma560.yaml
       (Corke's toolbox model after Armstrong, Khatib and Burdick 1986), written for statics
       by scripts/dh_to_mjcf.py. Angles in degrees, MJCF's default. -->
  <include file="puma560-defaults.xml"/>
  <worldbody>
    <body name="link1" pos="0 0 0">
      <joint name="j1" range="-160 160"/>
      <body name="link2" pos="0 0 0" axisangle="1 0 0 90">
        <joint name="j2" range="-45 225"/>
        <inertial pos="0.068 0.006 0.2275" mass="17.4" diaginertia="0.01 0.01 0.01"/>
        <body name="link3" pos="0.4318 0 0">
          <joint name="j3" range="-225 45"/>
          <inertial pos="0 0.07 0.16415" mass="4.8" diaginertia="0.01 0.01 0.01"/>
          <body name="link4" pos="0.0203 0 0.15005" axisangle="1 0 0 -90">
            <joint name="j4" range="-110 170"/>
            <inertial pos="0 0 0.4508" mass="0.82" diaginertia="0.01 0.01 0.01"/>
            <body name="link5" pos="0 0 0.4318" axisangle="1 0 0 90">
              <joint name="j5" range="-100 100"/>
              <inertial pos="0 0 0" mass="0.34" diaginertia="0.01 0.01 0.01"/>
              <body name="link6" pos="0 0 0" axisangle="1 0 0 -90">
                <joint name="j6" range="-266 266"/>
                <inertial pos="0 0 0.032" mass="0.09" diaginertia="0.01 0.01 0.01"/>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
