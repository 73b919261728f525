name: m
convention: planar
joints:
  - {type: revolute, a: 1, mass: 1}
sensor: {bias: [1, 2, 3, 4, 5, 6]}
