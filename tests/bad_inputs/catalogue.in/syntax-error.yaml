name: t
convention: planar
joints:
  - {type: revolute, a: [1
