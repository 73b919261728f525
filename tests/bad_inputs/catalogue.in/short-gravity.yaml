name: t
convention: planar
gravity: [0, -9.81]
joints:
  - {type: revolute}
