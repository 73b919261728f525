name: h
convention: planar
home: [10, 20]
joints:
  - {type: revolute, a: 0.5}
  - {type: revolute, a: 0.5}
  - {type: revolute, a: 0.1}
