name: t
convention: planar
joints:
  - {type: revolute, tau_max: -5}
