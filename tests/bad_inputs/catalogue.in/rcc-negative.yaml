name: rcc-negative
convention: dh
joints:
  - {type: revolute, d: 0.3, alpha: 90}
  - {type: revolute, a: 0.4}
rcc: {centre: 0.1, lateral: 1000, cocking: -5}
