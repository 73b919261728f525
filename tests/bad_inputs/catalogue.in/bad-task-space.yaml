name: t
convention: planar
task_space: [x, phi]
joints:
  - {type: revolute}
