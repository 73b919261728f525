name: m
convention: planar
joints:
  - {type: revolute, a: 1, mass: 1, torque_constant: 0.1, efficiency: 1.2}
