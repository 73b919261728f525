name: dh
convention: dh
joints:
  - {type: revolute, d: 0.3, alpha: 1.5708}
  - {type: revolute, a: 0.4}
