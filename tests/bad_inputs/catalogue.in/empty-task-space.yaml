name: t
convention: planar
task_space: []
joints:
  - {type: revolute}
