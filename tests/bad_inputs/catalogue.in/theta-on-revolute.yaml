name: t
convention: dh
joints:
  - {type: revolute, theta: 30}
