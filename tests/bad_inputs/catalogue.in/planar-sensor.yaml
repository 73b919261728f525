name: m
convention: planar
gravity: [0, -9.81, 0]
joints:
  - {type: revolute, a: 1, mass: 1}
  - {type: revolute, a: 1, mass: 1}
  - {type: revolute, a: 0.2, mass: 1}
sensor: {xyz: [0.1, 0, 0], load: {mass: 0.5}, bias: [0.1, 0.2, 0.01]}
