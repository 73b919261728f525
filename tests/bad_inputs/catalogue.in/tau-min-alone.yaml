name: tau-min-alone
convention: planar
joints:
  - {type: revolute, a: 0.5, tau_min: -5}
