# Unimation PUMA 560, standard DH. Kinematics, masses and centres of mass as in P. Corke's
# Robotics Toolbox model mdl_puma560 (after Armstrong, Khatib and Burdick, "The explicit
# dynamic model and inertial parameters of the PUMA 560 arm", ICRA 1986). com is in each
# link's DH frame; joint ranges are the toolbox's qlim. No base or tool offset.
name: puma560-sensor
description: Unimation PUMA 560 with a wrist force/torque sensor and a 1.5 kg gripper (sensor example)
convention: dh
gravity: [0, 0, -9.81]
joints:
  - {name: j1, type: revolute, a: 0,      alpha: 90,  d: 0,       mass: 0,    com: [0, 0, 0],                 limits: [-160, 160]}
  - {name: j2, type: revolute, a: 0.4318, alpha: 0,   d: 0,       mass: 17.4, com: [-0.3638, 0.006, 0.2275],  limits: [-45, 225]}
  - {name: j3, type: revolute, a: 0.0203, alpha: -90, d: 0.15005, mass: 4.8,  com: [-0.0203, -0.0141, 0.070], limits: [-225, 45]}
  - {name: j4, type: revolute, a: 0,      alpha: 90,  d: 0.4318,  mass: 0.82, com: [0, 0.019, 0],             limits: [-110, 170]}
  - {name: j5, type: revolute, a: 0,      alpha: -90, d: 0,       mass: 0.34, com: [0, 0, 0],                 limits: [-100, 100]}
  - {name: j6, type: revolute, a: 0,      alpha: 0,   d: 0,       mass: 0.09, com: [0, 0, 0.032],             limits: [-266, 266]}
# A force/torque sensor 5 cm out from the flange (DH frame 6), turned 30 degrees about its z axis,
# carrying a 1.5 kg gripper whose centre of mass is 4 cm out along the sensor's z axis; the bias
# is what this sensor read with nothing on it (illustrative values).
sensor: {xyz: [0, 0, 0.05], rpy: [0, 0, 30], load: {mass: 1.5, com: [0.01, 0, 0.04]}, bias: [1, -2, 0.5, 0.02, -0.01, 0.03]}
