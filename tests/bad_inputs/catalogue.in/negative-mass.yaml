name: neg
convention: planar
joints:
  - {type: revolute, a: 0.5, mass: -2}
