# ur5-springs.yaml with a remote centre of compliance (RCC) on the flange, a 0.08 m plate
# spacing and a 0.12 m peg beyond it. Illustrative device values (not a vendor's):
# the compliance centre 0.15 m out along the flange's z axis, near the peg's tip.
name: ur5-rcc
description: UR5 with illustrative joint stiffnesses and an RCC on the flange
convention: dh
gravity: [0, 0, -9.81]
tool: {xyz: [0, 0, 0.2]}
rcc: {xyz: [0, 0, 0.08], centre: 0.07, lateral: 20000, axial: 400000, cocking: 60, torsional: 300}
joints:
  - {name: shoulder_pan,  type: revolute, a: 0,        alpha: 90,  d: 0.089159, mass: 3.7,    com: [0, -0.02561, 0.00193],  limits: [-360, 360], tau_max: 150, stiffness: 40000}
  - {name: shoulder_lift, type: revolute, a: -0.425,   alpha: 0,   d: 0,        mass: 8.393,  com: [0.2125, 0, 0.11336],    limits: [-360, 360], tau_max: 150, stiffness: 40000}
  - {name: elbow,         type: revolute, a: -0.39225, alpha: 0,   d: 0,        mass: 2.275,  com: [0.15, 0, 0.0265],       limits: [-360, 360], tau_max: 150, stiffness: 30000}
  - {name: wrist_1,       type: revolute, a: 0,        alpha: 90,  d: 0.10915,  mass: 1.219,  com: [0, -0.0018, 0.01634],   limits: [-360, 360], tau_max: 28, stiffness: 8000}
  - {name: wrist_2,       type: revolute, a: 0,        alpha: -90, d: 0.09465,  mass: 1.219,  com: [0, 0.0018, 0.01634],    limits: [-360, 360], tau_max: 28, stiffness: 8000}
  - {name: wrist_3,       type: revolute, a: 0,        alpha: 0,   d: 0.0823,   mass: 0.1879, com: [0, 0, -0.001159],       limits: [-360, 360], tau_max: 28, stiffness: 8000}
