name: two-r-limits
convention: planar
gravity: [0, -9.81, 0]
joints:
  - {name: a, type: revolute, a: 1, tau_max: 1}
  - {name: b, type: revolute, a: 1, tau_max: 1}
