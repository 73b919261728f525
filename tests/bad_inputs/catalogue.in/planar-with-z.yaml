name: flat
convention: planar
task_space: [x, y, z]
joints:
  - {type: revolute, a: 0.5}
  - {type: revolute, a: 0.5}
  - {type: revolute, a: 0.1}
