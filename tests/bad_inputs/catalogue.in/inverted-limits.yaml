name: t
convention: planar
joints:
  - {type: revolute, limits: [90, -90]}
