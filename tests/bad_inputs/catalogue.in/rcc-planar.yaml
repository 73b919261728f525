name: rcc-planar
convention: planar
joints:
  - {type: revolute, a: 0.5}
rcc: {centre: 0.1, lateral: 1000}
