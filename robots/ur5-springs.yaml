# The UR5 of ur5.yaml (Universal Robots' DH and mass table) with joint stiffnesses for the
# compliance examples. The stiffnesses (N m/rad) are illustrative values of the order of
# harmonic-drive joints, not Universal Robots data.
name: ur5-springs
description: UR5 with illustrative joint stiffnesses
convention: dh
gravity: [0, 0, -9.81]
joints:
  - {name: shoulder_pan,  type: revolute, a: 0,        alpha: 90,  d: 0.089159, mass: 3.7,    com: [0, -0.02561, 0.00193],  limits: [-360, 360], tau_max: 150, stiffness: 40000}
  - {name: shoulder_lift, type: revolute, a: -0.425,   alpha: 0,   d: 0,        mass: 8.393,  com: [0.2125, 0, 0.11336],    limits: [-360, 360], tau_max: 150, stiffness: 40000}
  - {name: elbow,         type: revolute, a: -0.39225, alpha: 0,   d: 0,        mass: 2.275,  com: [0.15, 0, 0.0265],       limits: [-360, 360], tau_max: 150, stiffness: 30000}
  - {name: wrist_1,       type: revolute, a: 0,        alpha: 90,  d: 0.10915,  mass: 1.219,  com: [0, -0.0018, 0.01634],   limits: [-360, 360], tau_max: 28, stiffness: 8000}
  - {name: wrist_2,       type: revolute, a: 0,        alpha: -90, d: 0.09465,  mass: 1.219,  com: [0, 0.0018, 0.01634],    limits: [-360, 360], tau_max: 28, stiffness: 8000}
  - {name: wrist_3,       type: revolute, a: 0,        alpha: 0,   d: 0.0823,   mass: 0.1879, com: [0, 0, -0.001159],       limits: [-360, 360], tau_max: 28, stiffness: 8000}
