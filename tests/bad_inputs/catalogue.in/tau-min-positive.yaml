name: tau-min-positive
convention: planar
joints:
  - {type: revolute, a: 0.5, tau_max: 10, tau_min: 2}
