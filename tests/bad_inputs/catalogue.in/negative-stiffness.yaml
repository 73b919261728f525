name: m
convention: planar
joints:
  - {type: revolute, a: 1, stiffness: -50}
