name: x
convention planar
joints:
  - {type: revolute, a: 1}
