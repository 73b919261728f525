# A planar 3R arm whose task space is position only: J^T is 3 x 2 and has no inverse.
name: three-joint-2d-task
convention: planar
task_space: [x, y]
gravity: [0, -9.81, 0]
joints:
  - {type: revolute, a: 0.5, mass: 1, com: [-0.25, 0, 0]}
  - {type: revolute, a: 0.5, mass: 1, com: [-0.25, 0, 0]}
  - {type: revolute, a: 0.1}
